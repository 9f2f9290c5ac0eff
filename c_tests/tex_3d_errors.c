/* tex_3d_errors: the errors of 3D textures (GL 1.2) as softpipe records them, and the state
 * they answer: GL_MAX_3D_TEXTURE_SIZE, binding a 2D name to GL_TEXTURE_3D, glTexImage3D's
 * checks (target, level past log2 of the largest size, border, negative and too large sizes,
 * formats and types, depth formats), the proxy's answers, glTexSubImage3D and
 * glCopyTexSubImage3D outside the image and of levels not given, GL_TEXTURE_WRAP_R, the
 * image-height and skip-images pixel-store modes, glGetTexImage and glGetTexLevelParameter
 * of 3D levels; each call followed by glGetError. Text mode: the lines must equal softpipe's. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
static GLubyte img[8 * 8 * 8 * 4], out[8 * 8 * 8 * 4];
static int n;
#define CHECK(call) do { call; printf("%3d %-92s 0x%04X\n", ++n, #call, glGetError()); } while (0)
static void level_params(GLenum target, int level) {
  GLint w = -7, h = -7, d = -7, f = -7, b = -7;
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &f);
  glGetTexLevelParameteriv(target, level, GL_TEXTURE_BORDER, &b);
  printf("    0x%04X level %d: %d x %d x %d format 0x%04X border %d (0x%04X)\n", target, level, w, h, d, f, b, glGetError());
}
static void display(void) {
  GLint v = -7, i;
  for (i = 0; i < (int)sizeof img; i++) img[i] = (GLubyte)(i * 7);
  CHECK(glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &v)); printf("    max %d\n", v);
  CHECK(glGetIntegerv(GL_TEXTURE_BINDING_3D, &v)); printf("    binding %d\n", v);
  CHECK(glBindTexture(GL_TEXTURE_2D, 1));
  CHECK(glBindTexture(GL_TEXTURE_3D, 1));
  CHECK(glBindTexture(GL_TEXTURE_3D, 2));
  CHECK(glBindTexture(GL_PROXY_TEXTURE_3D, 2));
  CHECK(glGetIntegerv(GL_TEXTURE_BINDING_3D, &v)); printf("    binding %d\n", v);
  CHECK(glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, -1, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA + 7, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA + 7, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4096, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 5, 3, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  level_params(GL_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 6, 4, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  level_params(GL_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  level_params(GL_TEXTURE_3D, 0);
  level_params(GL_TEXTURE_3D, 1);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 2048, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  level_params(GL_PROXY_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4096, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  level_params(GL_PROXY_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 1024, 1024, 1024, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  level_params(GL_PROXY_TEXTURE_3D, 0);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA + 7, GL_UNSIGNED_BYTE, NULL));
  CHECK(glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 3, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, -1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 2, 2, -2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 1, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_PROXY_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 3, 0, 0, 0, 0, 2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, -2, 2));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_3D, 1, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glCopyTexSubImage3D(GL_PROXY_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1));
  CHECK(glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 2, 2, 0));
  CHECK(glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
  CHECK(glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_NEAREST));
  CHECK(glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v)); printf("    wrap r 0x%04X\n", v);
  CHECK(glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, &v)); printf("    2D wrap r 0x%04X\n", v);
  CHECK(glTexParameteri(GL_PROXY_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP));
  CHECK(glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3));
  CHECK(glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1));
  CHECK(glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1));
  CHECK(glPixelStorei(GL_UNPACK_SKIP_IMAGES, -1));
  CHECK(glPixelStorei(GL_PACK_IMAGE_HEIGHT, 5));
  CHECK(glPixelStorei(GL_PACK_SKIP_IMAGES, 2));
  CHECK(glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &v)); printf("    unpack image height %d\n", v);
  CHECK(glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &v)); printf("    unpack skip images %d\n", v);
  CHECK(glGetIntegerv(GL_PACK_IMAGE_HEIGHT, &v)); printf("    pack image height %d\n", v);
  CHECK(glGetIntegerv(GL_PACK_SKIP_IMAGES, &v)); printf("    pack skip images %d\n", v);
  CHECK(glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
  CHECK(glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9));
  CHECK(glPopClientAttrib());
  CHECK(glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &v)); printf("    unpack image height popped %d\n", v);
  /* Unpacked with image height 3 and one image skipped; packed with image height 5 and two
   * images skipped: a 2x2x2 RGBA image, its texels at the rows those modes name. */
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img));
  for (i = 0; i < (int)sizeof out; i++) out[i] = 0xEE;
  CHECK(glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
  printf("   ");
  for (i = 0; i < 2 * 2 * 5 * 4 + 40; i++) printf(" %d", out[i + 2 * 5 * 2 * 4]);
  printf("\n");
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
  CHECK(glGetTexImage(GL_TEXTURE_3D, 1, GL_RGBA, GL_UNSIGNED_BYTE, out));
  CHECK(glGetTexImage(GL_TEXTURE_3D, 12, GL_RGBA, GL_UNSIGNED_BYTE, out));
  CHECK(glGetTexImage(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
  CHECK(glGetTexImage(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out));
  level_params(GL_TEXTURE_3D, 12);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, &v));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH, &v)); printf("    2D depth %d\n", v);
  CHECK(glEnable(GL_TEXTURE_3D));
  CHECK(glGetIntegerv(GL_TEXTURE_3D, &v)); printf("    enabled %d\n", v);
  CHECK(glIsEnabled(GL_TEXTURE_3D));
  CHECK(glDisable(GL_TEXTURE_3D));
  CHECK(glDeleteTextures(1, (GLuint[]){2}));
  CHECK(glGetIntegerv(GL_TEXTURE_BINDING_3D, &v)); printf("    binding after delete %d\n", v);
  glFlush();
}
int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(16, 16);
  glutCreateWindow("tex_3d_errors");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
