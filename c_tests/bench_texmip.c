/* bench_texmip: `glint bench`'s texmip scene (bench/texmip.c), its first frame: a lit floor
 * receding to the horizon and 25 lit gluSpheres, all textured with one gluBuild2DMipmaps image
 * (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE), so that the scene the bench times is also one the
 * suite checks against softpipe. */
#include "../bench/texmip.c"
