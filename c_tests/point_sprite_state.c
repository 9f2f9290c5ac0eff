/* point_sprite_state: GL_POINT_SPRITE's state as softpipe records it: GL_COORD_REPLACE per
 * texture unit through glTexEnv/glGetTexEnv (its values, a bad one, other targets and names),
 * GL_POINT_SPRITE_COORD_ORIGIN through glPointParameter, and what glPushAttrib(GL_POINT_BIT)
 * and GL_ENABLE_BIT restore. Text mode: the lines must equal softpipe's. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
#define C(call) do { call; printf("%-60s 0x%04X\n", #call, glGetError()); } while (0)
static void display(void) {
  GLint v = -7; GLfloat f = -7;
  C(glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &v)); printf("origin 0x%04X sprite %d\n", v, glIsEnabled(GL_POINT_SPRITE));
  C(glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v)); printf("replace %d\n", v);
  C(glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, 2));
  C(glTexEnvf(GL_POINT_SPRITE, GL_COORD_REPLACE, 1.0f));
  C(glGetTexEnvfv(GL_POINT_SPRITE, GL_COORD_REPLACE, &f)); printf("replace %g\n", f);
  C(glTexEnvi(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, GL_REPLACE));
  C(glGetTexEnviv(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, &v));
  C(glTexEnvi(GL_TEXTURE_ENV, GL_COORD_REPLACE, GL_TRUE));
  C(glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT));
  C(glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_TEXTURE_2D));
  C(glPointParameterf(GL_POINT_SPRITE_COORD_ORIGIN, (GLfloat)GL_UPPER_LEFT));
  C(glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &v)); printf("origin 0x%04X\n", v);
  C(glActiveTexture(GL_TEXTURE3));
  C(glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v)); printf("unit 3 replace %d\n", v);
  C(glActiveTexture(GL_TEXTURE0));
  C(glPushAttrib(GL_POINT_BIT));
  C(glEnable(GL_POINT_SPRITE));
  C(glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE));
  C(glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT));
  printf("set: sprite %d\n", glIsEnabled(GL_POINT_SPRITE));
  C(glPopAttrib());
  glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v); printf("popped: sprite %d replace %d", glIsEnabled(GL_POINT_SPRITE), v);
  glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &v); printf(" origin 0x%04X\n", v);
  C(glPushAttrib(GL_ENABLE_BIT)); C(glEnable(GL_POINT_SPRITE)); C(glPopAttrib()); printf("enable popped: sprite %d\n", glIsEnabled(GL_POINT_SPRITE));
  glFlush();
}
int main(int c, char **v) { glutInit(&c, v); glutInitDisplayMode(GLUT_RGB); glutCreateWindow("x"); glutDisplayFunc(display); glutMainLoop(); return 0; }
