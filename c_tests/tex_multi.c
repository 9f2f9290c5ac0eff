/* tex_multi: a brick wall lit by a light map, the classic two-unit multitexture of a course's
 * texture lecture. Unit 0 holds the base texture (GL_MODULATE with the quad's smooth colour),
 * unit 1 a luminance light map (GL_MODULATE with unit 0's result), its coordinates from
 * glMultiTexCoord2f and turned by unit 1's own texture matrix. Left: immediate mode. Right:
 * the same wall from vertex arrays, each unit's coordinates given by glClientActiveTexture and
 * glTexCoordPointer (unit 1 from glInterleavedArrays' GL_T2F_V3F). Below: unit 1 alone (unit 0
 * disabled), unit 0 alone with unit 1's light map incomplete (skipped), and GL_ADD on unit 1
 * over GL_REPLACE on unit 0, from glMultiTexCoord's other forms. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <math.h>

static GLubyte bricks[32][32][3], light[16][16];
static GLuint names[3];

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 32; i++)
        for (j = 0; j < 32; j++) {
            int mortar = i % 8 == 0 || (j + (i / 8 % 2) * 8) % 16 == 0;
            bricks[i][j][0] = (GLubyte)(mortar ? 200 : 150 + (i * 7 + j * 3) % 60);
            bricks[i][j][1] = (GLubyte)(mortar ? 200 : 50 + (i * 5) % 30);
            bricks[i][j][2] = (GLubyte)(mortar ? 190 : 40);
        }
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            float dx = (j - 7.5f) / 8.0f, dy = (i - 7.5f) / 8.0f;
            float l = 1.0f - (dx * dx + dy * dy);
            light[i][j] = (GLubyte)(l < 0.15f ? 38 : l * 255.0f);
        }
}

static void init(void)
{
    make_images();
    glGenTextures(3, names);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bricks);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* An incomplete light map: a mipmapped filter with one level. */
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    /* Unit 1's texture matrix: the light map turned a little about its centre. */
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
}

static void wall_immediate(float x, float y, float w, float h)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.9f, 0.8f);
    glTexCoord2f(0.0f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f); glVertex2f(x, y);
    glColor3f(0.8f, 1.0f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 2.7f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f); glVertex2f(x + w, y);
    glColor3f(0.9f, 0.8f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 2.7f, 1.9f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f); glVertex2f(x + w, y + h);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.9f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f); glVertex2f(x, y + h);
    glEnd();
}

static void wall_arrays(float x, float y, float w, float h)
{
    GLfloat base[8] = { 0, 0, 2.7f, 0, 2.7f, 1.9f, 0, 1.9f };
    GLfloat colors[12] = { 1, 0.9f, 0.8f, 0.8f, 1, 0.9f, 0.9f, 0.8f, 1, 1, 1, 1 };
    /* GL_T2F_V3F: unit 1's coordinates and the positions, interleaved. */
    GLfloat interleaved[20] = { 0, 0, x, y, 0, 1, 0, x + w, y, 0, 1, 1, x + w, y + h, 0, 0, 1, x, y + h, 0 };
    glClientActiveTexture(GL_TEXTURE1);
    glInterleavedArrays(GL_T2F_V3F, 0, interleaved);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, base);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
}

static void display(void)
{
    GLdouble s[2] = { 1.0, 0.0 };
    GLint st[2] = { 1, 1 };
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 4.0, 0.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    wall_immediate(0.1f, 2.1f, 1.8f, 1.8f);
    wall_arrays(2.1f, 2.1f, 1.8f, 1.8f);
    /* Unit 1 alone. */
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    wall_immediate(0.1f, 0.1f, 1.2f, 1.8f);
    /* Unit 0 alone: unit 1 is enabled with an incomplete texture. */
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    wall_immediate(1.4f, 0.1f, 1.2f, 1.8f);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    /* GL_ADD on unit 1 over GL_REPLACE on unit 0, other glMultiTexCoord forms. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_TRIANGLE_FAN);
    glMultiTexCoord2dv(GL_TEXTURE1_ARB, s); glMultiTexCoord1f(GL_TEXTURE0, 0.0f); glVertex2f(2.7f, 0.1f);
    glMultiTexCoord2iARB(GL_TEXTURE1_ARB, 1, 0); glMultiTexCoord4f(GL_TEXTURE0, 2.0f, 0.0f, 0.0f, 1.0f); glVertex2f(3.9f, 0.1f);
    glMultiTexCoord2iv(GL_TEXTURE1, st); glMultiTexCoord3s(GL_TEXTURE0, 2, 2, 0); glVertex2f(3.9f, 1.9f);
    glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f); glMultiTexCoord2d(GL_TEXTURE0, 0.0, 2.0); glVertex2f(2.7f, 1.9f);
    glEnd();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(400, 400);
    glutCreateWindow("tex_multi");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
