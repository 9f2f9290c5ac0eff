/* tex_state_14: the texture state of GL 1.4 and GL_EXT_texture_filter_anisotropic as softpipe
 * records it: GL_GENERATE_MIPMAP and its hint, GL_TEXTURE_COMPARE_MODE/FUNC,
 * GL_DEPTH_TEXTURE_MODE and GL_TEXTURE_MAX_ANISOTROPY_EXT (defaults, every accepted value, the
 * errors of bad ones, the largest anisotropy and a value above it), depth textures' uploads
 * (a depth internal format with colour data and the reverse, GL_DEPTH_COMPONENT16/24/32, the
 * level parameters they answer, sub-images, glGetTexImage of depths in floats and of colours
 * from a depth texture) and glCopyTexImage2D from the depth buffer. Each call is followed by
 * glGetError. Text mode: the lines must equal softpipe's. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

#ifndef GL_TEXTURE_MAX_ANISOTROPY_EXT
#define GL_TEXTURE_MAX_ANISOTROPY_EXT 0x84FE
#define GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT 0x84FF
#endif

static int n;
#define CHECK(call) do { call; printf("%3d %-88s 0x%04X\n", ++n, #call, glGetError()); } while (0)

static void print_param(GLenum pname, const char *name)
{
    GLint i = -7;
    GLfloat f = -7.0f;
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &i);
    glGetTexParameterfv(GL_TEXTURE_2D, pname, &f);
    printf("    %s: %d / %g (error 0x%04X)\n", name, i, f, glGetError());
}

static void print_level(const char *what)
{
    GLint w = -7, f = -7, depth = -7, red = -7, lum = -7;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &depth);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &red);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE, &lum);
    printf("    %s: width %d, format 0x%04X, depth bits %d, red %d, luminance %d (error 0x%04X)\n", what, w, f, depth, red, lum, glGetError());
}

static void params(void)
{
    GLint v = -7;
    GLfloat f = -7.0f;
    printf("-- parameters\n");
    glBindTexture(GL_TEXTURE_2D, 1);
    print_param(GL_GENERATE_MIPMAP, "GL_GENERATE_MIPMAP");
    print_param(GL_TEXTURE_COMPARE_MODE, "GL_TEXTURE_COMPARE_MODE");
    print_param(GL_TEXTURE_COMPARE_FUNC, "GL_TEXTURE_COMPARE_FUNC");
    print_param(GL_DEPTH_TEXTURE_MODE, "GL_DEPTH_TEXTURE_MODE");
    print_param(GL_TEXTURE_MAX_ANISOTROPY_EXT, "GL_TEXTURE_MAX_ANISOTROPY_EXT");
    CHECK(glGetIntegerv(GL_GENERATE_MIPMAP_HINT, &v)); printf("    hint 0x%04X\n", v);
    CHECK(glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST));
    CHECK(glGetIntegerv(GL_GENERATE_MIPMAP_HINT, &v)); printf("    hint 0x%04X\n", v);
    CHECK(glHint(GL_GENERATE_MIPMAP_HINT, GL_LINEAR));
    CHECK(glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &f)); printf("    max anisotropy %g\n", f);
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 2));
    print_param(GL_GENERATE_MIPMAP, "GL_GENERATE_MIPMAP");
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL));
    print_param(GL_TEXTURE_COMPARE_MODE, "GL_TEXTURE_COMPARE_MODE");
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NEVER));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NOTEQUAL));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ALWAYS));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NONE));
    print_param(GL_TEXTURE_COMPARE_FUNC, "GL_TEXTURE_COMPARE_FUNC");
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED));
    print_param(GL_DEPTH_TEXTURE_MODE, "GL_DEPTH_TEXTURE_MODE");
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.5f));
    print_param(GL_TEXTURE_MAX_ANISOTROPY_EXT, "GL_TEXTURE_MAX_ANISOTROPY_EXT");
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 100.0f));
    print_param(GL_TEXTURE_MAX_ANISOTROPY_EXT, "GL_TEXTURE_MAX_ANISOTROPY_EXT");
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0.5f));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0));
    print_param(GL_TEXTURE_MAX_ANISOTROPY_EXT, "GL_TEXTURE_MAX_ANISOTROPY_EXT");
}

static void depth_textures(void)
{
    static GLfloat depths[4] = { 0.0f, 0.25f, 0.5f, 1.0f };
    static GLubyte colours[16];
    GLfloat out[8];
    GLubyte bytes[16];
    int i;
    printf("-- depth textures\n");
    glBindTexture(GL_TEXTURE_2D, 2);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, colours));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    print_level("GL_DEPTH_COMPONENT");
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    print_level("GL_DEPTH_COMPONENT16");
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    print_level("GL_DEPTH_COMPONENT32");
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 4, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depths));
    print_level("GL_DEPTH_COMPONENT24");
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, colours));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths + 3));
    memset(out, 0, sizeof out);
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out));
    printf("    depths:");
    for (i = 0; i < 4; i++)
        printf(" %.6f", out[i]);
    printf("\n");
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, bytes));
    printf("    as shorts: %02x%02x %02x%02x %02x%02x %02x%02x\n", bytes[1], bytes[0], bytes[3], bytes[2], bytes[5], bytes[4], bytes[7], bytes[6]);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    printf("    under GL_DEPTH_SCALE 0.5: %.6f %.6f %.6f %.6f\n", out[0], out[1], out[2], out[3]);
    glBindTexture(GL_TEXTURE_2D, 3);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, colours));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths));
}

static void copies(void)
{
    GLfloat out[4];
    printf("-- depth copies\n");
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.5f); glVertex3f(2, 0, 0.5f); glVertex3f(2, 2, 0.5f); glVertex3f(0, 2, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_2D, 4);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 1, 1, 2, 2, 0));
    print_level("copied");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    printf("    copied depths: %.6f %.6f %.6f %.6f\n", out[0], out[1], out[2], out[3]);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 0, 0, 2, 2, 0));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    printf("    16-bit copy: %.6f %.6f %.6f %.6f\n", out[0], out[1], out[2], out[3]);
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 4, 4, 1, 1));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    printf("    after a sub-image copy: %.6f %.6f %.6f %.6f\n", out[0], out[1], out[2], out[3]);
    CHECK(glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0));
}

static void display(void)
{
    params();
    depth_textures();
    copies();
    fflush(stdout);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(16, 16);
    glutCreateWindow("tex_state_14");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
