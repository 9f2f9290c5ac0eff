/* tex_errors: the errors of the texture calls, each followed by glGetError, and texture state
 * read back (object names, bindings, parameters, level sizes) to show what a refused call left
 * alone. Text mode: the printed lines must be identical on glint and on OSMesa. */
#include <GL/glut.h>
#include <stdio.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-66s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static GLubyte texels[4 * 8 * 8];

static void print_level(const char *name, GLenum target, int level)
{
    GLint w = -7, h = -7, f = -7, border = -7;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_BORDER, &border);
    printf("    %s level %d: %d x %d, format 0x%04X, border %d (error 0x%04X)\n", name, level, w, h, f, border, glGetError());
}

static void print_param(const char *name, GLenum pname)
{
    GLint v[4] = { -7, -7, -7, -7 };
    GLfloat f[4] = { -7, -7, -7, -7 };
    glGetTexParameteriv(GL_TEXTURE_2D, pname, v);
    glGetTexParameterfv(GL_TEXTURE_2D, pname, f);
    printf("    %s = %d (%g) (error 0x%04X)\n", name, v[0], f[0], glGetError());
}

static void objects(void)
{
    GLuint names[3] = { 0, 0, 0 };
    GLint bound = -7;
    GLboolean resident[2];
    GLfloat priorities[2] = { 0.5f, 2.0f };
    printf("-- objects\n");
    CHECK(glGenTextures(-1, names));
    CHECK(glGenTextures(3, names));
    printf("    names %u %u %u, glIsTexture(first) before binding = %d\n", names[0], names[1], names[2], glIsTexture(names[0]));
    CHECK(glBindTexture(GL_TEXTURE_2D, names[0]));
    printf("    glIsTexture(first) after binding = %d\n", glIsTexture(names[0]));
    CHECK(glBindTexture(GL_TEXTURE_1D, names[0]));
    CHECK(glBindTexture(GL_TEXTURE_2D + 1, names[1]));
    CHECK(glBindTexture(GL_TEXTURE_1D, names[1]));
    CHECK(glBindTexture(GL_TEXTURE_2D, 77));
    printf("    glIsTexture(77) = %d\n", glIsTexture(77));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    printf("    GL_TEXTURE_BINDING_2D = %d\n", bound);
    CHECK(glDeleteTextures(-2, names));
    CHECK(glDeleteTextures(1, names + 0));
    CHECK(glBindTexture(GL_TEXTURE_2D, names[2]));
    CHECK(glDeleteTextures(1, names + 2));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    printf("    GL_TEXTURE_BINDING_2D after deleting the bound texture = %d, glIsTexture = %d\n", bound, glIsTexture(names[2]));
    CHECK(glPrioritizeTextures(-1, names, priorities));
    CHECK(glPrioritizeTextures(2, names + 1, priorities));
    printf("    resident = %d\n", glAreTexturesResident(1, names + 1, resident));
    report("glAreTexturesResident(1, names + 1, resident)");
    CHECK(glAreTexturesResident(-1, names, resident));
    CHECK(glGetError());
    glBindTexture(GL_TEXTURE_2D, 0);
}

static void images(void)
{
    printf("-- glTexImage2D and glTexImage1D\n");
    glBindTexture(GL_TEXTURE_2D, 100);
    CHECK(glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, 5, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA + 7, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_FLOAT + 9, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_BITMAP, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 20000, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 4096, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    print_level("2D", GL_TEXTURE_2D, 0);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    print_level("2D", GL_TEXTURE_2D, 0);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE_ALPHA, 4, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels));
    print_level("2D", GL_TEXTURE_2D, 1);
    print_level("2D", GL_TEXTURE_2D, 2);
    CHECK(glTexImage2D(GL_TEXTURE_2D, 2, 3, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
    print_level("2D", GL_TEXTURE_2D, 2);
    CHECK(glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexImage1D(GL_TEXTURE_1D, 0, GL_ALPHA, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, texels));
    print_level("1D", GL_TEXTURE_1D, 0);
    printf("-- proxies\n");
    CHECK(glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    print_level("proxy 2D", GL_PROXY_TEXTURE_2D, 0);
    CHECK(glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 40000, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    print_level("proxy 2D", GL_PROXY_TEXTURE_2D, 0);
    print_level("2D after proxies", GL_TEXTURE_2D, 0);
}

static void sub_images(void)
{
    printf("-- glTexSubImage2D\n");
    CHECK(glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 4, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA + 7, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 5, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage1D(GL_TEXTURE_1D, 0, 6, 3, GL_ALPHA, GL_UNSIGNED_BYTE, texels));
    CHECK(glTexSubImage1D(GL_TEXTURE_1D, 0, 2, 3, GL_ALPHA, GL_UNSIGNED_BYTE, texels));
}

static void parameters(void)
{
    GLfloat border[4] = { 0.25f, 0.5f, 2.0f, -1.0f };
    printf("-- glTexParameter\n");
    print_param("GL_TEXTURE_MIN_FILTER", GL_TEXTURE_MIN_FILTER);
    print_param("GL_TEXTURE_MAG_FILTER", GL_TEXTURE_MAG_FILTER);
    print_param("GL_TEXTURE_WRAP_S", GL_TEXTURE_WRAP_S);
    print_param("GL_TEXTURE_MAX_LEVEL", GL_TEXTURE_MAX_LEVEL);
    print_param("GL_TEXTURE_MIN_LOD", GL_TEXTURE_MIN_LOD);
    CHECK(glTexParameteri(GL_TEXTURE_3D + 1, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_RGB));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT));
    CHECK(glTexParameteri(GL_TEXTURE_2D, 0x1234, 0));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -3));
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3));
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.5f));
    CHECK(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3.0f));
    CHECK(glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border));
    CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1));
    print_param("GL_TEXTURE_MIN_FILTER", GL_TEXTURE_MIN_FILTER);
    print_param("GL_TEXTURE_WRAP_T", GL_TEXTURE_WRAP_T);
    print_param("GL_TEXTURE_MAX_LEVEL", GL_TEXTURE_MAX_LEVEL);
    print_param("GL_TEXTURE_MIN_LOD", GL_TEXTURE_MIN_LOD);
    print_param("GL_TEXTURE_PRIORITY", GL_TEXTURE_PRIORITY);
    print_param("GL_TEXTURE_BORDER_COLOR", GL_TEXTURE_BORDER_COLOR);
    CHECK(print_param("0x1234", 0x1234));
    {
        GLint v = -7;
        glGetTexParameteriv(GL_TEXTURE_3D + 1, GL_TEXTURE_MIN_FILTER, &v);
        report("glGetTexParameteriv(GL_TEXTURE_3D + 1, ...)");
        glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v);
        report("glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, ...)");
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, 0x1234, &v);
        report("glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, 0x1234, ...)");
    }
}

static void environment(void)
{
    GLfloat color[4] = { 0.2f, 1.5f, -0.5f, 0.75f };
    GLfloat got[4] = { -7, -7, -7, -7 };
    GLint mode = -7;
    printf("-- glTexEnv\n");
    CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR));
    CHECK(glTexEnvi(GL_TEXTURE_ENV + 1, GL_TEXTURE_ENV_MODE, GL_DECAL));
    CHECK(glTexEnvi(GL_TEXTURE_ENV, 0x1234, GL_DECAL));
    CHECK(glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND));
    CHECK(glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color));
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
    printf("    mode 0x%04X, colour %g %g %g %g (error 0x%04X)\n", mode, got[0], got[1], got[2], got[3], glGetError());
    CHECK(glGetTexEnviv(GL_TEXTURE_ENV, 0x1234, &mode));
    printf("-- inside glBegin/glEnd\n");
    glBegin(GL_POINTS);
    glBindTexture(GL_TEXTURE_2D, 0);
    glEnd();
    report("glBindTexture inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glEnd();
    report("glTexImage2D inside glBegin/glEnd");
    {
        GLint max = -7;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
        printf("    GL_MAX_TEXTURE_SIZE = %d (error 0x%04X)\n", max, glGetError());
    }
}

static void display(void)
{
    int i;
    for (i = 0; i < (int)sizeof texels; i++)
        texels[i] = (GLubyte)(i * 7);
    report("after window creation");
    objects();
    images();
    sub_images();
    parameters();
    environment();
    fflush(stdout);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("tex_errors");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
