/* tex_cube_errors: the errors of cube maps (GL 1.3) as softpipe records them, and the state
 * they answer: binding a name to a second target, a face or the proxy given to glBindTexture,
 * GL_TEXTURE_CUBE_MAP given to the image calls (which take faces), faces that are not square
 * (checked after the format and type), levels past log2(GL_MAX_CUBE_MAP_TEXTURE_SIZE), the
 * proxy's answers, sub-images of faces not given, glCopyTexImage2D and glGetTexImage of faces,
 * texture parameters of a face, enabling a face, texgen of R; each call followed by glGetError.
 * Text mode: the lines must equal softpipe's. */
#include <GL/glut.h>
#include <stdio.h>
static GLubyte img[64 * 64 * 4];
static int n;
#define CHECK(call) do { call; printf("%3d %-80s 0x%04X\n", ++n, #call, glGetError()); } while (0)
static void display(void) {
  GLint v = -7; GLfloat f[4];
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP, 1));
  CHECK(glBindTexture(GL_TEXTURE_2D, 1));
  CHECK(glBindTexture(GL_TEXTURE_2D, 2));
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP, 2));
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 3));
  CHECK(glBindTexture(GL_PROXY_TEXTURE_CUBE_MAP, 3));
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP, 1));
  CHECK(glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v)); printf("    binding %d\n", v);
  CHECK(glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v)); printf("    max %d\n", v);
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA + 7, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA + 7, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 2, 3, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 13, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 12, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 12, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 6, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, 5, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage1D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v)); printf("    proxy w %d\n", v);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v)); printf("    proxy w %d\n", v);
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v)); printf("    proxy w %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_WIDTH, &v)); printf("    -z w %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_WIDTH, &v)); printf("    +x w %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 13, GL_TEXTURE_WIDTH, &v));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 4, 4, 0));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 0, 0, 4, 2, 0));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 0, 0, 4, 4, 0));
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 0, 0, 8192, 8192, 0));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 1, 1, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 1, 1, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 1, 1, 0, 0, 2, 2));
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
  CHECK(glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &v)); printf("    wrap r %x\n", v);
  CHECK(glGetTexParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_WRAP_R, &v));
  CHECK(glEnable(GL_TEXTURE_CUBE_MAP));
  CHECK(glGetBooleanv(GL_TEXTURE_CUBE_MAP, (GLboolean *)&v)); printf("    enabled %d\n", v & 0xff);
  CHECK(glEnable(GL_TEXTURE_CUBE_MAP_POSITIVE_X));
  CHECK(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
  CHECK(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
  CHECK(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
  CHECK(glDisable(GL_TEXTURE_CUBE_MAP));
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP, 0));
  CHECK(glDeleteTextures(1, (GLuint[]){1}));
  CHECK(glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v)); printf("    binding %d\n", v);
  fflush(stdout);
  glutSwapBuffers();
}
int main(int argc, char **argv) {
  glutInit(&argc, argv); glutInitDisplayMode(GLUT_RGBA|GLUT_DOUBLE);
  glutInitWindowSize(16,16); glutCreateWindow("p"); glutDisplayFunc(display); glutMainLoop(); return 0;
}
