/* tex_combine_state: GL_COMBINE's state through glGetTexEnv, text mode. The initial values
 * of every pname; each accepted value set and read back (as an integer and as a float); the
 * errors: a function, source or operand GL does not have (GL_DOT3_RGB for alpha, a colour
 * operand for alpha, GL_TEXTURE8), a scale other than 1, 2 and 4, a mode that is not one;
 * per unit, and through glPushAttrib(GL_TEXTURE_BIT) and a display list. GL_ZERO and GL_ONE
 * as sources and NV_texture_env_combine4's fourth argument are left out (Mesa takes them from
 * extensions glint does not have). The extensions that advertise it. The printed lines must be identical on glint and on OSMesa. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

static int line_number;

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-72s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static const GLenum pnames[] = {
    GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB,
    GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA, GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB,
    GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE,
};

static void print_env(const char *when)
{
    unsigned k;
    printf("  %s:", when);
    for (k = 0; k < sizeof pnames / sizeof pnames[0]; k++) {
        GLint i = -7;
        GLfloat f = -7.0f;
        glGetTexEnviv(GL_TEXTURE_ENV, pnames[k], &i);
        glGetTexEnvfv(GL_TEXTURE_ENV, pnames[k], &f);
        printf(" 0x%04X=%d/%g", pnames[k], i, f);
    }
    printf(" (0x%04X)\n", glGetError());
}

static void display(void)
{
    static const GLenum rgb[] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_BLEND, GL_DECAL, GL_COMBINE };
    static const GLenum sources[] = { GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE3, GL_TEXTURE7, GL_TEXTURE8, GL_TEXTURE31, GL_SRC_COLOR };
    static const GLenum operands[] = { GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_TEXTURE };
    static const float scales[] = { 1.0f, 2.0f, 4.0f, 0.0f, 3.0f, 0.5f, 8.0f, -1.0f };
    char what[128];
    unsigned k;
    GLuint list;
    static const char *extensions[] = { "GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar",
                                        "GL_ARB_texture_env_dot3", "GL_ARB_texture_env_add", "GL_EXT_texture_env_combine" };
    glClear(GL_COLOR_BUFFER_BIT);
    for (k = 0; k < sizeof extensions / sizeof extensions[0]; k++)
        printf("  %s: %d\n", extensions[k], glutExtensionSupported(extensions[k]));
    print_env("initial");
    CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE));
    CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT));
    CHECK(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DOT3_RGB));
    for (k = 0; k < sizeof rgb / sizeof rgb[0]; k++) {
        GLint i = -7, j = -7;
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb[k]);
        GLenum e1 = glGetError();
        glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLfloat)rgb[k]);
        GLenum e2 = glGetError();
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &i);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, &j);
        printf("    function 0x%04X: rgb 0x%04X -> 0x%04X, alpha 0x%04X -> 0x%04X\n", rgb[k], e1, i, e2, j);
    }
    for (k = 0; k < sizeof sources / sizeof sources[0]; k++) {
        GLint v[6];
        GLenum e[6];
        int n;
        for (n = 0; n < 3; n++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + n, sources[k]);
            e[n] = glGetError();
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + n, sources[k]);
            e[3 + n] = glGetError();
            glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB + n, &v[n]);
            glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + n, &v[3 + n]);
        }
        printf("    source 0x%04X:", sources[k]);
        for (n = 0; n < 6; n++)
            printf(" 0x%04X->0x%04X", e[n], v[n]);
        printf("\n");
    }
    for (k = 0; k < sizeof operands / sizeof operands[0]; k++) {
        GLint v[6];
        GLenum e[6];
        int n;
        for (n = 0; n < 3; n++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + n, operands[k]);
            e[n] = glGetError();
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + n, operands[k]);
            e[3 + n] = glGetError();
            glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND0_RGB + n, &v[n]);
            glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + n, &v[3 + n]);
        }
        printf("    operand 0x%04X:", operands[k]);
        for (n = 0; n < 6; n++)
            printf(" 0x%04X->0x%04X", e[n], v[n]);
        printf("\n");
    }
    for (k = 0; k < sizeof scales / sizeof scales[0]; k++) {
        GLfloat f = -7.0f;
        GLint i = -7;
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[k]);
        GLenum e1 = glGetError();
        glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, (GLint)scales[k]);
        GLenum e2 = glGetError();
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &f);
        glGetTexEnviv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &i);
        printf("    scale %g: rgb 0x%04X -> %g, alpha 0x%04X -> %d\n", scales[k], e1, f, e2, i);
    }
    print_env("after the loops");
    /* Per unit, saved and restored, and compiled. */
    glActiveTexture(GL_TEXTURE3);
    print_env("unit 3");
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_TEXTURE6);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
    glActiveTexture(GL_TEXTURE3);
    print_env("unit 3 changed");
    glPopAttrib();
    print_env("popped (active unit 3 again)");
    glActiveTexture(GL_TEXTURE0);
    print_env("unit 0 popped");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE2);
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
    glEndList();
    report("compiled");
    glActiveTexture(GL_TEXTURE2);
    glCallList(list);
    report("called on unit 2");
    print_env("unit 2 after the list");
    sprintf(what, "glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB + 3, ...)");
    {
        GLint i = -7;
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB + 7, &i);
        report("glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB + 7)");
        glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_COMBINE_RGB, &i);
        report("glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_COMBINE_RGB)");
        glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_COMBINE_RGB, GL_ADD);
        report("glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_COMBINE_RGB, GL_ADD)");
    }
    glFlush();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("tex_combine_state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
