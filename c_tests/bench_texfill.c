/* bench_texfill: `glint bench`'s texfill scene (bench/fill.c with -DTEXTURED), its first frame:
 * 20 near-full-screen smooth-coloured quads at 1280x960, each textured GL_LINEAR and
 * GL_MODULATE with a 256x256 RGBA image, so that the scene the bench times is also one the
 * suite checks against softpipe. */
#define TEXTURED
#include "../bench/fill.c"
