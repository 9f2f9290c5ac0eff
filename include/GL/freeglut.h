/* glint's <GL/freeglut.h>: everything is in <GL/glut.h> (freeglut_std.h and freeglut_ext.h in one). */
#include <GL/glut.h>
