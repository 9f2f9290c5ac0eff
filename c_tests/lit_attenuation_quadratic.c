/* lit_attenuation_quadratic: GL_QUADRATIC_ATTENUATION. Three views side by side differ only in the quadratic
 * term k_q (k_c = 1, k_l = 0): left k_q = 0.02, middle k_q = 0.15, right k_q = 0.6.
 * Brightness falls off as 1/(1 + k_q d^2): a bright pool near the light
 * and a fast fade behind it.
 * The scene is in lit_attenuation_scene.h. */
#define ATTENUATION_LEFT 1.0, 0.0, 0.02
#define ATTENUATION_MIDDLE 1.0, 0.0, 0.15
#define ATTENUATION_RIGHT 1.0, 0.0, 0.6
#define WINDOW_TITLE "quadratic attenuation"

#include "lit_attenuation_scene.h"
