/* extreme_float_overflow: normals whose lighting leaves f32's range, one lit sphere per panel
 * (see extreme_lit_panels.h): a unit reference; GL_NORMALIZE of tiny (1e-30) and huge (1e30)
 * normals and under a modelview z scale of 1e-30 (which multiplies the normal's z by 1e30),
 * where f32's x*x + y*y + z*z is 0 or infinity but exact arithmetic gives unit normals; and
 * an unnormalized 1e30 normal with no blue in the specular material, where (n.H)^30 is
 * infinite in f32 and times the zero blue NaN, but exactly 0 (blue saturates from the
 * diffuse term). tests/extremes_exact.rs compares glint and softpipe with the exact answer. */
#include "extreme_lit_panels.h"

static const struct panel table[] = {
    { BASE_PANEL, .name = "unit_reference" },
    { BASE_PANEL, .name = "tiny_normal_1e-30_normalize", .normal_scale = 1e-30f, .normalize = 1 },
    { BASE_PANEL, .name = "huge_normal_1e30_normalize", .normal_scale = 1e30f, .normalize = 1 },
    { BASE_PANEL, .name = "z_scale_1e-30_normalize", .z_scale = 1e-30f, .normalize = 1 },
    { BASE_PANEL, .name = "huge_normal_1e30_no_blue_specular", .normal_scale = 1e30f, .mat_specular = { 1, 1, 0, 1 } },
};

int main(int argc, char **argv)
{
    return run_panels(argc, argv, table, sizeof table / sizeof table[0], "extreme float overflow");
}
