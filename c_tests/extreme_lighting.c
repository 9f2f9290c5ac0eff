/* extreme_lighting: the lighting equation at the ends of its parameter ranges, one lit sphere
 * per panel (see extreme_lit_panels.h): GL_SHININESS 0 and 128, GL_SPOT_EXPONENT 0 and 128,
 * GL_SPOT_CUTOFF 0, 90 and 180, all attenuation terms 0 (a division by zero), constant and
 * quadratic attenuation 1e6, light colours above 1 and below 0, material colours above 1 and
 * below 0. Left to right, top to bottom in the order of the table. */
#include "extreme_lit_panels.h"

static const struct panel table[] = {
    { BASE_PANEL, .name = "shininess_0", .shininess = 0 },
    { BASE_PANEL, .name = "shininess_128", .shininess = 128 },
    { BASE_PANEL, .name = "spot_exponent_0", .light_position = { 0, 0, 80, 1 }, .spot_cutoff = 20, .spot_exponent = 0 },
    { BASE_PANEL, .name = "spot_exponent_128", .light_position = { 0, 0, 80, 1 }, .spot_cutoff = 90, .spot_exponent = 128 },
    { BASE_PANEL, .name = "spot_cutoff_0", .light_position = { 0, 0, 80, 1 }, .spot_cutoff = 0 },
    { BASE_PANEL, .name = "spot_cutoff_90", .light_position = { 0, 0, 35, 1 }, .spot_direction = { 1, 0, 0 }, .spot_cutoff = 90 },
    { BASE_PANEL, .name = "spot_cutoff_180", .light_position = { 0, 0, 35, 1 }, .spot_direction = { 1, 0, 0 }, .spot_cutoff = 180 },
    { BASE_PANEL, .name = "attenuation_all_0", .attenuation = { 0, 0, 0 } },
    { BASE_PANEL, .name = "constant_attenuation_1e6", .attenuation = { 1e6f, 0, 0 } },
    { BASE_PANEL, .name = "quadratic_attenuation_1e6", .attenuation = { 1, 0, 1e6f } },
    { BASE_PANEL, .name = "lights_above_1_below_0", .light_ambient = { -0.2f, 0.5f, 2, 1 },
      .light_diffuse = { 3, -0.5f, 1.5f, 1 }, .light_specular = { 2, 2, -1, 1 } },
    { BASE_PANEL, .name = "materials_above_1_below_0", .mat_ambient = { 4, 0, -2, 1 },
      .mat_diffuse = { 1.5f, -1, 0.4f, 1 }, .mat_specular = { -1, 2, 0.5f, 1 },
      .mat_emission = { -0.3f, 0.1f, 0.6f, 1 }, .model_ambient = { 0.2f, -0.5f, 0.3f, 1 } },
};

int main(int argc, char **argv)
{
    return run_panels(argc, argv, table, sizeof table / sizeof table[0], "extreme lighting");
}
