/* point_smooth_blend: point_smooth with GL_BLEND (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, as the
 * Red Book blends its smooth points) and alpha written, so that the coverage a smooth point
 * puts in alpha is seen: 1 inside the inner radius, falling to 0 at the rim. softpipe selects
 * the two cases the wrong way round (hard rims, alpha raised inside), so the rims differ on
 * purpose (README, tolerances.tsv). */
#define BLEND 1
#include "point_smooth.c"
