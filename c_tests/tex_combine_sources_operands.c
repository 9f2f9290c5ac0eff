/* tex_combine_sources_operands: GL_COMBINE's sources, operands and scales, and the crossbar
 * (GL_TEXTUREn as a source, ARB_texture_env_crossbar / GL 1.4). Two units: unit 0 a colour
 * gradient, unit 1 a luminance-alpha checker. Row 1: unit 0 GL_INTERPOLATE of the texture and
 * the primary colour by the constant colour's alpha, then each operand (GL_SRC_COLOR,
 * GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) of the texture in GL_REPLACE,
 * and the alpha operands through blending. Row 2: unit 1 reading unit 0's texel (GL_TEXTURE0)
 * and its own (GL_TEXTURE1) with GL_MODULATE, unit 0 reading unit 1's texel while unit 1
 * adds GL_PREVIOUS and the constant colour scaled by 2, GL_ADD_SIGNED with an RGB scale of 4
 * and an alpha scale of 2, GL_SUBTRACT of the primary colour from GL_PREVIOUS. Row 3: a
 * disabled unit named where softpipe and GL agree. A source naming a unit that does not
 * texture where the function reads it is left out: GL 1.4 has that unit blend as if it were
 * disabled, softpipe reads black (README's differences; `context::texture::stage`'s tests).
 * The window's size puts every quad edge and texel boundary at least 0.13 pixel from a pixel
 * centre: a fragment there is no rounding tie. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte gradient[16][16][4], checker[8][8][2];
static GLuint names[3];

static void init(void)
{
    int i, j;
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            gradient[i][j][0] = (GLubyte)(j * 16);
            gradient[i][j][1] = (GLubyte)(i * 16);
            gradient[i][j][2] = (GLubyte)(200 - i * 6);
            gradient[i][j][3] = (GLubyte)(255 - j * 14);
        }
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            checker[i][j][0] = (GLubyte)((i + j) % 2 ? 230 : 70);
            checker[i][j][1] = (GLubyte)(i * 30 + 20);
        }
    glGenTextures(3, names);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, checker);
    /* Incomplete: a mipmapped filter, one level. */
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, checker);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glActiveTexture(GL_TEXTURE0);
}

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.3f, 0.2f, 1.0f); glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 0); glVertex2f(x, y);
    glColor4f(0.2f, 0.8f, 0.4f, 0.6f); glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 2, 0); glVertex2f(x + 0.9f, y);
    glColor4f(0.3f, 0.4f, 0.9f, 0.3f); glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 2, 2); glVertex2f(x + 0.9f, y + 0.9f);
    glColor4f(0.8f, 0.8f, 0.2f, 0.8f); glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 2); glVertex2f(x, y + 0.9f);
    glEnd();
}

/* Sets the active unit's combine: functions, then sources and operands of RGB and alpha. */
static void combine(GLenum rgb, GLenum alpha, const GLenum *sources, const GLenum *operands)
{
    int n;
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha);
    for (n = 0; n < 3; n++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + n, sources[n]);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + n, sources[3 + n]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + n, operands[n]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + n, operands[3 + n]);
    }
}

static void unit(int u, int enabled)
{
    glActiveTexture(GL_TEXTURE0 + u);
    if (enabled)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
}

static void display(void)
{
    static const GLenum operands[4] = { GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA };
    GLfloat constant[4] = { 0.2f, 0.5f, 0.7f, 0.35f };
    int i;
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 6.0, 0.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(0.0f, 2.45f, 6.0f, 2.55f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    /* Row 1: unit 0 alone. */
    unit(0, 1);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    {
        GLenum s[6] = { GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT };
        GLenum o[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        combine(GL_INTERPOLATE, GL_INTERPOLATE, s, o);
        quad(0.05f, 2.05f);
    }
    for (i = 0; i < 4; i++) {
        GLenum s[6] = { GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT };
        GLenum o[6] = { operands[i], GL_SRC_COLOR, GL_SRC_ALPHA, operands[2 + i % 2], GL_SRC_ALPHA, GL_SRC_ALPHA };
        combine(GL_REPLACE, GL_REPLACE, s, o);
        quad(1.05f + i, 2.05f);
    }
    {
        GLenum s[6] = { GL_CONSTANT, GL_PRIMARY_COLOR, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_TEXTURE };
        GLenum o[6] = { GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        combine(GL_MODULATE, GL_ADD, s, o);
        quad(5.05f, 2.05f);
    }
    /* Row 2: two units, the crossbar. */
    glDisable(GL_BLEND);
    {
        GLenum s0[6] = { GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT };
        GLenum o0[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        GLenum s1[6] = { GL_TEXTURE0, GL_TEXTURE1, GL_CONSTANT, GL_TEXTURE1, GL_TEXTURE0, GL_CONSTANT };
        GLenum o1[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        unit(0, 1);
        combine(GL_REPLACE, GL_REPLACE, s0, o0);
        unit(1, 1);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
        combine(GL_MODULATE, GL_MODULATE, s1, o1);
        quad(0.05f, 1.05f);
    }
    {
        GLenum s0[6] = { GL_TEXTURE1, GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE1, GL_PREVIOUS, GL_CONSTANT };
        GLenum o0[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        GLenum s1[6] = { GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE };
        GLenum o1[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        unit(0, 1);
        combine(GL_REPLACE, GL_REPLACE, s0, o0);
        unit(1, 1);
        combine(GL_ADD, GL_ADD, s1, o1);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
        quad(1.05f, 1.05f);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    }
    {
        GLenum s1[6] = { GL_PREVIOUS, GL_TEXTURE, GL_CONSTANT, GL_PREVIOUS, GL_TEXTURE, GL_CONSTANT };
        GLenum o1[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        unit(1, 1);
        combine(GL_ADD_SIGNED, GL_ADD_SIGNED, s1, o1);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
        quad(2.05f, 1.05f);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
    }
    {
        GLenum s1[6] = { GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT };
        GLenum o1[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA };
        unit(1, 1);
        combine(GL_SUBTRACT, GL_SUBTRACT, s1, o1);
        quad(3.05f, 1.05f);
    }
    {
        GLenum s1[6] = { GL_TEXTURE, GL_TEXTURE0, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE, GL_PREVIOUS };
        GLenum o1[6] = { GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        unit(1, 1);
        combine(GL_INTERPOLATE, GL_INTERPOLATE, s1, o1);
        quad(4.05f, 1.05f);
    }
    /* Row 3: unit 1 adding its texel to unit 2's (a unit that is disabled) after unit 0
     * gave unit 1's texel too; unit 0 naming a disabled unit in an argument its function
     * does not read. */
    {
        GLenum s1[6] = { GL_TEXTURE2, GL_TEXTURE, GL_CONSTANT, GL_TEXTURE, GL_TEXTURE, GL_CONSTANT };
        GLenum o1[6] = { GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA };
        GLenum s3[6] = { GL_TEXTURE, GL_TEXTURE, GL_TEXTURE5, GL_TEXTURE, GL_TEXTURE, GL_TEXTURE5 };
        unit(1, 1);
        combine(GL_ADD, GL_REPLACE, s1, o1);
        quad(0.05f, 0.05f);
        unit(1, 0);
        unit(0, 1);
        combine(GL_REPLACE, GL_REPLACE, s3, o1);
        quad(1.05f, 0.05f);
    }
    unit(1, 0);
    unit(0, 0);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(356, 178);
    glutCreateWindow("tex_combine_sources_operands");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
