/* lit_attenuation_linear: GL_LINEAR_ATTENUATION. Three views side by side differ only in the linear term
 * k_l (k_c = 1, k_q = 0): left k_l = 0.1, middle k_l = 0.4, right k_l = 1.2.
 * Brightness falls off as 1/(1 + k_l d): far spheres and the far floor fade.
 * The scene is in lit_attenuation_scene.h. */
#define ATTENUATION_LEFT 1.0, 0.1, 0.0
#define ATTENUATION_MIDDLE 1.0, 0.4, 0.0
#define ATTENUATION_RIGHT 1.0, 1.2, 0.0
#define WINDOW_TITLE "linear attenuation"

#include "lit_attenuation_scene.h"
