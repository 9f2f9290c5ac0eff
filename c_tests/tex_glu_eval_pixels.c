/* tex_glu_eval_pixels: texture coordinates from GLU, evaluators and the raster position, as a
 * course's texture lecture uses them:
 * - top left: the Red Book's texturesurf, a Bezier surface whose texture coordinates come from
 *   a GL_MAP2_TEXTURE_COORD_2 evaluator (glMapGrid2f, glEvalMesh2), textured by an image
 *   made with gluScaleImage from a 20x12 one to 64x64 and mipmapped with gluBuild2DMipmaps;
 * - top right: a gluSphere and a gluCylinder with gluQuadricTexture, the sphere with the
 *   mipmapped image, the cylinder with a 1D stripe texture from gluBuild1DMipmaps;
 * - bottom: a GL_MAP1_TEXTURE_COORD_1 curve (glEvalMesh1 as a thick line strip), and
 *   glDrawPixels drawn with GL_TEXTURE_2D enabled: its fragments take the texture coordinates
 *   of the raster position (glTexCoord before glRasterPos), under GL_MODULATE; bitmaps above
 *   them, untextured (softpipe textures a bitmap at coordinates of its own, not the raster
 *   position's: README). */
#include <GL/glut.h>

static GLfloat control[4][4][3];
static const GLfloat tex_points[2][2][2] = { { { 0, 0 }, { 1, 0 } }, { { 0, 1 }, { 1, 1 } } };
static const GLfloat curve[4][3] = { { -0.9f, -0.6f, 0 }, { -0.4f, -0.1f, 0 }, { 0.2f, -0.95f, 0 }, { 0.9f, -0.5f, 0 } };
static const GLfloat curve_s[2] = { 0.0f, 1.0f };
static GLubyte small[12][20][3];
static GLubyte image[64][64][3];
static GLubyte stripes[32][4];
static GLubyte bitmap[16 * 2];
static GLubyte pixels[12][16][4];
static GLuint names[2];
static GLUquadric *quadric;

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 12; i++)
        for (j = 0; j < 20; j++) {
            int on = ((i / 3) + (j / 4)) % 2;
            small[i][j][0] = (GLubyte)(on ? 240 : 30 + j * 8);
            small[i][j][1] = (GLubyte)(on ? 200 : 40 + i * 12);
            small[i][j][2] = (GLubyte)(on ? 50 : 200);
        }
    gluScaleImage(GL_RGB, 20, 12, GL_UNSIGNED_BYTE, small, 64, 64, GL_UNSIGNED_BYTE, image);
    for (i = 0; i < 32; i++) {
        stripes[i][0] = (GLubyte)(i % 8 < 4 ? 250 : 40);
        stripes[i][1] = (GLubyte)(i * 8);
        stripes[i][2] = (GLubyte)(i % 8 < 4 ? 60 : 220);
        stripes[i][3] = 255;
    }
    for (i = 0; i < 16; i++) {
        bitmap[2 * i] = (GLubyte)(0xF0 >> (i % 4));
        bitmap[2 * i + 1] = (GLubyte)(0x3C << (i % 3));
    }
    for (i = 0; i < 12; i++)
        for (j = 0; j < 16; j++) {
            pixels[i][j][0] = (GLubyte)(j * 16);
            pixels[i][j][1] = (GLubyte)(255 - i * 20);
            pixels[i][j][2] = 128;
            pixels[i][j][3] = 255;
        }
}

static void init(void)
{
    int u, v;
    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            control[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            control[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            control[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
    make_images();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, image);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 32, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &control[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &tex_points[0][0][0]);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 1, 2, curve_s);
    quadric = gluNewQuadric();
    gluQuadricTexture(quadric, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
}

static void surface(void)
{
    glViewport(0, 128, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid2f(20, 0.0f, 1.0f, 20, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_TEXTURE_2D);
}

static void quadrics(void)
{
    glViewport(128, 128, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0);
    glPushMatrix();
    glTranslatef(-0.9f, 0.6f, 0);
    glRotatef(-70, 1, 0, 0);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glEnable(GL_TEXTURE_2D);
    gluSphere(quadric, 1.1, 32, 24);
    glDisable(GL_TEXTURE_2D);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.0f, -1.2f, 0);
    glRotatef(-80, 1, 0, 0);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    glEnable(GL_TEXTURE_1D);
    gluCylinder(quadric, 0.8, 0.5, 2.2, 28, 6);
    glDisable(GL_TEXTURE_1D);
    glPopMatrix();
}

static void curve_and_pixels(void)
{
    int i;
    glViewport(0, 0, 256, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    glLineWidth(5.0f);
    glMapGrid1f(40, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glLineWidth(1.0f);
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_TEXTURE_COORD_1);
    glDisable(GL_TEXTURE_1D);

    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (i = 0; i < 5; i++) {
        glColor3f(1.0f, 0.8f - 0.15f * i, 0.2f + 0.15f * i);
        glDisable(GL_TEXTURE_2D);
        glRasterPos2f(-0.2f + 0.22f * i, 0.3f);
        glBitmap(16, 16, 0, 0, 0, 0, bitmap);
        glEnable(GL_TEXTURE_2D);
        glColor3f(1, 1, 1);
        glTexCoord2f(0.9f - 0.2f * i, 0.7f);
        glRasterPos2f(-0.2f + 0.22f * i, -0.05f);
        glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    glClearColor(0.12f, 0.12f, 0.18f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    surface();
    quadrics();
    curve_and_pixels();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_glu_eval_pixels");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
