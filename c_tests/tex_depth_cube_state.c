/* tex_depth_cube_state: the state of depth cube maps and of generated levels, as softpipe
 * records it: depth faces given, copied from the depth buffer, updated and read back (a face
 * of depths takes no colour data, and the other way round), a depth cube map's proxy, level
 * parameters (GL_TEXTURE_DEPTH_SIZE), compare mode, depth mode and anisotropy on cube maps and
 * 3D textures; GL_GENERATE_MIPMAP of a 3D texture given without data (its levels' sizes, and
 * GL_TEXTURE_MAX_LEVEL, which leaves the levels after it as they were), and of a 1D depth
 * texture whose base level is level 2. A 3D depth texture (even a proxy) is
 * GL_INVALID_OPERATION. Each call followed by glGetError; text mode: the lines must equal
 * softpipe's. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
static GLfloat img[64*64]; static int n;
#define CHECK(call) do { call; printf("%3d %-90s 0x%04X\n", ++n, #call, glGetError()); } while (0)
static void display(void)
{
  GLint v=-7; GLfloat f=-7;
  CHECK(glBindTexture(GL_TEXTURE_CUBE_MAP, 1));
  CHECK(glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL));
  CHECK(glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT16, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_DEPTH_COMPONENT16, 8, 8, 0, GL_RGBA, GL_FLOAT, img));
  CHECK(glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_DEPTH_SIZE, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_INTERNAL_FORMAT, &v)); printf("  0x%x\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_TEXTURE_RED_SIZE, &v)); printf("  %d\n", v);
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 1, 1, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, img));
  CHECK(glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img));
  glClearDepth(0.25); glClear(GL_DEPTH_BUFFER_BIT);
  CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_DEPTH_COMPONENT, 0, 0, 8, 8, 0));
  CHECK(glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 0, 0, 0, 0, 4, 4));
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img)); printf("  %g\n", img[0]);
  CHECK(glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, GL_FLOAT, img));
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE));
  CHECK(glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, &v)); printf("  0x%x\n", v);
  CHECK(glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, GL_ALPHA));
  CHECK(glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0.5f));
  CHECK(glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_ANISOTROPY_EXT, 100.0f));
  CHECK(glGetTexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_ANISOTROPY_EXT, &f)); printf("  %g\n", f);
  CHECK(glBindTexture(GL_TEXTURE_3D, 2));
  CHECK(glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 8.0f));
  CHECK(glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_MAX_ANISOTROPY_EXT, &f)); printf("  %g\n", f);
  CHECK(glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE));
  CHECK(glGetTexParameteriv(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, &v)); printf("  %d\n", v);
  CHECK(glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 4, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 2, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 3, GL_TEXTURE_DEPTH, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 3, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 4, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 1));
  CHECK(glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_3D, 2, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glBindTexture(GL_TEXTURE_1D, 3));
  CHECK(glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE));
  CHECK(glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_BASE_LEVEL, 2));
  CHECK(glTexImage1D(GL_TEXTURE_1D, 2, GL_DEPTH_COMPONENT, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img));
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_1D, 5, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_1D, 6, GL_TEXTURE_WIDTH, &v)); printf("  %d\n", v);
  CHECK(glGetTexLevelParameteriv(GL_TEXTURE_1D, 3, GL_TEXTURE_DEPTH_SIZE, &v)); printf("  %d\n", v);
  glutSwapBuffers();
  exit(0);
}
int main(int argc, char **argv)
{
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(32, 32);
  glutCreateWindow("tex_depth_cube_state");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
