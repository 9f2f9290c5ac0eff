/* lit_attenuation_constant: GL_CONSTANT_ATTENUATION alone. Three views side by side differ only in the
 * constant term k_c (k_l = k_q = 0): left k_c = 0.5, middle k_c = 1, right k_c = 2.5.
 * k_c < 1 brightens (and saturates), k_c > 1 dims uniformly at every distance;
 * the ambient term is attenuated as well.
 * The scene is in lit_attenuation_scene.h. */
#define ATTENUATION_LEFT 0.5, 0.0, 0.0
#define ATTENUATION_MIDDLE 1.0, 0.0, 0.0
#define ATTENUATION_RIGHT 2.5, 0.0, 0.0
#define WINDOW_TITLE "constant attenuation"

#include "lit_attenuation_scene.h"
