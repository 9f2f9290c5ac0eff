/* tex_env_wrap: a grid of small textured quads. Rows 1-2: the five environment modes
 * (GL_MODULATE, GL_DECAL, GL_BLEND with an environment colour, GL_REPLACE, GL_ADD) on a
 * smooth-coloured quad, for an RGBA, an RGB, a luminance, a luminance-alpha, an intensity and
 * an alpha texture (blended over a stripe, so alpha shows). Row 3: the wrap modes GL_REPEAT,
 * GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER (a border colour) and GL_MIRRORED_REPEAT with
 * coordinates from -1 to 2, GL_LINEAR. Row 4: glTexSubImage2D updates, a texture defined in a
 * display list (the list keeps the image as it was when compiled), glPushAttrib(GL_TEXTURE_BIT)
 * around a change of binding, mode and filter, and an incomplete texture (mipmapped filter, one
 * level), which draws untextured. */
#include <GL/glut.h>

static GLubyte rgba[8][8][4], lum[8][8][2];
static GLuint names[8];
static GLuint list;

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            rgba[i][j][0] = (GLubyte)(j * 36);
            rgba[i][j][1] = (GLubyte)(i * 36);
            rgba[i][j][2] = (GLubyte)((i + j) % 2 ? 255 : 40);
            rgba[i][j][3] = (GLubyte)(40 + i * 30);
            lum[i][j][0] = (GLubyte)((i * 8 + j) * 4);
            lum[i][j][1] = (GLubyte)(255 - j * 30);
        }
}

static void quad(float x, float y, float s0, float s1)
{
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.5, 0.2); glTexCoord2f(s0, s0); glVertex2f(x, y);
    glColor3f(0.2, 1.0, 0.5); glTexCoord2f(s1, s0); glVertex2f(x + 0.9f, y);
    glColor3f(0.5, 0.2, 1.0); glTexCoord2f(s1, s1); glVertex2f(x + 0.9f, y + 0.9f);
    glColor4f(1.0, 1.0, 1.0, 0.5); glTexCoord2f(s0, s1); glVertex2f(x, y + 0.9f);
    glEnd();
}

static void texture(GLuint name, GLint internal, GLenum format, const void *pixels)
{
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 8, 8, 0, format, GL_UNSIGNED_BYTE, pixels);
}

static void init(void)
{
    GLfloat env_color[4] = { 0.1, 0.6, 0.9, 0.3 };
    make_images();
    glGenTextures(8, names);
    texture(names[0], GL_RGBA, GL_RGBA, rgba);
    texture(names[1], GL_RGB, GL_RGBA, rgba);
    texture(names[2], GL_LUMINANCE, GL_LUMINANCE_ALPHA, lum);
    texture(names[3], GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, lum);
    texture(names[4], GL_INTENSITY, GL_LUMINANCE_ALPHA, lum);
    texture(names[5], GL_ALPHA, GL_LUMINANCE_ALPHA, lum);
    texture(names[6], GL_RGBA, GL_RGBA, rgba);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, names[7]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glEndList();
    /* Changed after compiling: the list must keep the image it was given. */
    rgba[0][0][0] = 255; rgba[1][1][1] = 0; rgba[2][2][2] = 0;
}

static void display(void)
{
    static const GLenum modes[5] = { GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD };
    static const GLenum wraps[5] = { GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT };
    GLfloat border[4] = { 1.0, 0.9, 0.1, 1.0 };
    GLubyte patch[2][3][4];
    int f, m, i;
    glClearColor(0.15, 0.15, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 6.0, 0.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A stripe under the alpha-blended quads. */
    glColor3f(0.9, 0.9, 0.9);
    glRectf(0.0, 4.3, 6.0, 4.6);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    for (f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, names[f]);
        for (m = 0; m < 5; m++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
            glPushMatrix();
            glTranslatef(f, 7.0 - m * 0.95f, 0.0);
            glScalef(1.0, 0.95, 1.0);
            quad(0.05, 0.0, 0.0, 1.0);
            glPopMatrix();
        }
    }
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, names[6]);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    for (i = 0; i < 5; i++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[(i + 1) % 5]);
        quad(0.05f + i * 1.2f, 1.9, -1.0, 2.0);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    /* Sub-image updates: a 3x2 patch into texture 0, a row into texture 1. */
    for (i = 0; i < 6; i++) {
        patch[i / 3][i % 3][0] = 255; patch[i / 3][i % 3][1] = (GLubyte)(i * 40);
        patch[i / 3][i % 3][2] = 0; patch[i / 3][i % 3][3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    quad(0.05, 0.5, 0.0, 1.0);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 3, 8, 1, GL_RGB, GL_UNSIGNED_BYTE, lum);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    quad(1.05, 0.5, 0.0, 1.0);
    glCallList(list);
    quad(2.05, 0.5, 0.0, 1.0);
    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, names[6]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(3.05, 0.5, 0.0, 1.0);
    glPopAttrib();
    quad(4.05, 0.5, 0.0, 1.0);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(360, 480);
    glutCreateWindow("tex_env_wrap");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
