/* tex_border_1d: a 1D texture given with a border (border 1: 10 texels, 8 inside), GL_LINEAR
 * and GL_CLAMP, on a quad whose s runs from -0.2 to 1.2. Mesa strips the border for gallium
 * drivers, as glint does: the 8 inner texels show, read from their place in the image's only
 * row, and GL_CLAMP blends the border colour in at the ends. */
#include <GL/glut.h>
static void display(void) {
  GLubyte t[10][4]; int i;
  for (i = 0; i < 10; i++) { t[i][0] = (GLubyte)(i * 25); t[i][1] = 200; t[i][2] = (GLubyte)(250 - i * 20); t[i][3] = 255; }
  glClear(GL_COLOR_BUFFER_BIT);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glEnable(GL_TEXTURE_1D);
  glBegin(GL_QUADS);
  glTexCoord1f(-0.2f); glVertex2f(-1, -1); glTexCoord1f(1.2f); glVertex2f(1, -1);
  glTexCoord1f(1.2f); glVertex2f(1, 1); glTexCoord1f(-0.2f); glVertex2f(-1, 1);
  glEnd();
  glFlush();
}
int main(int argc, char **argv) { glutInit(&argc, argv); glutInitWindowSize(64, 16); glutCreateWindow("tex_border_1d"); glutDisplayFunc(display); glutMainLoop(); return 0; }
