/* extreme_normals: normals far from unit length, one lit sphere per panel (see
 * extreme_lit_panels.h): a unit reference; a zero-length normal without and with
 * GL_NORMALIZE; tiny (1e-30) and huge (1e30) normals without GL_NORMALIZE; a singular modelview
 * (glScalef(1, 1, 0)) without and with GL_NORMALIZE; a modelview z scale of 1e30 with
 * GL_NORMALIZE. Left to right, top to bottom in the order of the table. The normals whose
 * lighting overflows or underflows f32 are in extreme_float_overflow.c. */
#include "extreme_lit_panels.h"

static const struct panel table[] = {
    { BASE_PANEL, .name = "unit_reference" },
    { BASE_PANEL, .name = "zero_normal", .normal_scale = 0 },
    { BASE_PANEL, .name = "zero_normal_normalize", .normal_scale = 0, .normalize = 1 },
    { BASE_PANEL, .name = "tiny_normal_1e-30", .normal_scale = 1e-30f },
    { BASE_PANEL, .name = "huge_normal_1e30", .normal_scale = 1e30f },
    { BASE_PANEL, .name = "singular_modelview", .z_scale = 0 },
    { BASE_PANEL, .name = "singular_modelview_normalize", .z_scale = 0, .normalize = 1 },
    { BASE_PANEL, .name = "z_scale_1e30_normalize", .z_scale = 1e30f, .normalize = 1 },
};

int main(int argc, char **argv)
{
    return run_panels(argc, argv, table, sizeof table / sizeof table[0], "extreme normals");
}
