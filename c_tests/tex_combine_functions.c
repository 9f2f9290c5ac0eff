/* tex_combine_functions: every GL_COMBINE function (GL 1.3's ARB_texture_env_combine and
 * _dot3) in a grid of quads. Columns: GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED,
 * GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA for RGB, each with the argument
 * defaults (the texture, the previous colour, the constant colour). Rows: the alpha function
 * the same (the dot products aside), shown by blending over a white stripe; RGB and alpha
 * scales 1, 2 and 4 down the rows. The quads are smooth-coloured and the texture an RGBA
 * gradient, so each function's shape shows. The window's size puts every quad edge and texel
 * boundary at least 0.2 pixel from a pixel centre: a fragment there is no rounding tie. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte image[16][16][4];

static void init(void)
{
    int i, j;
    GLfloat constant[4] = { 0.3f, 0.6f, 0.9f, 0.4f };
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            image[i][j][0] = (GLubyte)(j * 17);
            image[i][j][1] = (GLubyte)(i * 17);
            image[i][j][2] = (GLubyte)(255 - (i + j) * 8);
            image[i][j][3] = (GLubyte)(60 + j * 12);
        }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
}

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.1f, 1.0f); glTexCoord2f(0, 0); glVertex2f(x, y);
    glColor4f(0.1f, 0.9f, 0.3f, 0.5f); glTexCoord2f(1, 0); glVertex2f(x + 0.9f, y);
    glColor4f(0.2f, 0.3f, 1.0f, 0.8f); glTexCoord2f(1, 1); glVertex2f(x + 0.9f, y + 0.9f);
    glColor4f(0.9f, 0.9f, 0.9f, 0.2f); glTexCoord2f(0, 1); glVertex2f(x, y + 0.9f);
    glEnd();
}

static void display(void)
{
    static const GLenum rgb[8] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA };
    static const GLenum alpha[6] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT };
    static const float scales[3] = { 1.0f, 2.0f, 4.0f };
    int r, c;
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 8.0, 0.0, 7.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (r = 0; r < 7; r++)
        glRectf(0.0f, r + 0.4f, 8.0f, r + 0.6f);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (r = 0; r < 7; r++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha[r % 6]);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scales[r / 3 % 3]);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scales[(r + 1) % 3]);
        for (c = 0; c < 8; c++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb[c]);
            quad(c + 0.05f, r + 0.05f);
        }
    }
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(432, 378);
    glutCreateWindow("tex_combine_functions");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
