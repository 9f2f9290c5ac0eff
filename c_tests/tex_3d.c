/* tex_3d: 3D textures (GL 1.2) as a course's solid-texturing lecture shows them. A 16x16x8
 * RGBA volume (colour ramps along s and t, bands along r). Top row: slices of it at r = 0.3
 * (GL_NEAREST), between two slices (GL_LINEAR, the slices blended), and a quad whose r runs
 * across the volume; each wrap mode of r (GL_REPEAT, GL_CLAMP with a border colour,
 * GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT) on a quad whose r runs from -1 to
 * 2. Middle: a lit, rotated cube textured by its object coordinates (texgen of s, t and r),
 * the texture matrix scaling them. Bottom: a floor receding to the horizon with a mipmapped
 * volume (each level given by hand in its own colour, GL_LINEAR_MIPMAP_LINEAR, the level taken
 * from the steps of s, t and r), an image unpacked through GL_UNPACK_IMAGE_HEIGHT and
 * GL_UNPACK_SKIP_IMAGES, glTexSubImage3D over part of a slice and glCopyTexSubImage3D of the
 * framebuffer into another. The window's size keeps quad edges and texel boundaries at least
 * 0.1 pixel from pixel centres. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

#define S 16
#define T 16
#define R 8
static GLubyte volume[R][T][S][4];
static GLubyte padded[3 + R][6 + T][S][4];
static GLuint names[4];

static void make_volume(void)
{
    int i, j, k;
    for (k = 0; k < R; k++)
        for (i = 0; i < T; i++)
            for (j = 0; j < S; j++) {
                volume[k][i][j][0] = (GLubyte)(j * 16);
                volume[k][i][j][1] = (GLubyte)(i * 16);
                volume[k][i][j][2] = (GLubyte)(k % 2 ? 230 : 40 + k * 20);
                volume[k][i][j][3] = 255;
            }
    /* The same volume, its images 6 rows apart after 3 images: GL_UNPACK_IMAGE_HEIGHT
     * T + 6 and GL_UNPACK_SKIP_IMAGES 3 find it; the rows between hold white. */
    for (k = 0; k < 3 + R; k++)
        for (i = 0; i < T + 6; i++)
            for (j = 0; j < S; j++) {
                int inside = k >= 3 && i < T;
                padded[k][i][j][0] = inside ? volume[k - 3][i][j][1] : 255;
                padded[k][i][j][1] = inside ? volume[k - 3][i][j][2] : 255;
                padded[k][i][j][2] = inside ? volume[k - 3][i][j][0] : 255;
                padded[k][i][j][3] = 255;
            }
}

/* A mipmapped 8x8x8 volume, each level one colour with a darker checker. */
static void mipmapped_volume(void)
{
    static const GLubyte colours[4][3] = { { 230, 60, 50 }, { 60, 200, 70 }, { 50, 90, 230 }, { 230, 220, 60 } };
    static GLubyte level[8 * 8 * 8][4];
    int l, size, n;
    for (l = 0, size = 8; size >= 1; l++, size /= 2) {
        for (n = 0; n < size * size * size; n++) {
            int x = n % size, y = n / size % size, z = n / (size * size);
            int dark = (x + y + z) % 2;
            level[n][0] = (GLubyte)(colours[l][0] / (dark ? 2 : 1));
            level[n][1] = (GLubyte)(colours[l][1] / (dark ? 2 : 1));
            level[n][2] = (GLubyte)(colours[l][2] / (dark ? 2 : 1));
            level[n][3] = 255;
        }
        glTexImage3D(GL_TEXTURE_3D, l, GL_RGBA, size, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    }
}

static void init(void)
{
    GLfloat border[4] = { 1.0f, 0.5f, 0.0f, 1.0f };
    make_volume();
    glGenTextures(4, names);
    glBindTexture(GL_TEXTURE_3D, names[0]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, S, T, R, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_3D, names[1]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    mipmapped_volume();
    glBindTexture(GL_TEXTURE_3D, names[2]);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, T + 6);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, S, T, R, 0, GL_RGBA, GL_UNSIGNED_BYTE, padded);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, names[3]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, S, T, R, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 4, 4, 2, 8, 8, 3, GL_RGBA, GL_UNSIGNED_BYTE, volume[4]);
}

/* A quad at (x, y), 0.9 wide, its r running from r0 at the left to r1 at the right. */
static void quad(float x, float y, float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0.0f, 0.0f, r0); glVertex2f(x, y);
    glTexCoord3f(1.0f, 0.0f, r1); glVertex2f(x + 0.9f, y);
    glTexCoord3f(1.0f, 1.0f, r1); glVertex2f(x + 0.9f, y + 0.9f);
    glTexCoord3f(0.0f, 1.0f, r0); glVertex2f(x, y + 0.9f);
    glEnd();
}

static void top_row(void)
{
    static const GLenum wraps[5] = { GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT };
    int i;
    glBindTexture(GL_TEXTURE_3D, names[0]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad(0.05f, 3.05f, 0.3f, 0.3f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    quad(1.05f, 3.05f, 0.5f, 0.5f);
    quad(2.05f, 3.05f, 0.0f, 1.0f);
    for (i = 0; i < 5; i++) {
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, wraps[i]);
        quad(3.05f + i, 3.05f, -1.02f, 2.03f);
    }
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
}

static void solid_cube(void)
{
    GLfloat plane_s[4] = { 1.0f, 0.0f, 0.0f, 0.0f }, plane_t[4] = { 0.0f, 1.0f, 0.0f, 0.0f }, plane_r[4] = { 0.0f, 0.0f, 1.0f, 0.0f };
    GLfloat light[4] = { 0.4f, 0.8f, 1.0f, 0.0f };
    glBindTexture(GL_TEXTURE_3D, names[0]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, plane_r);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.7f, 0.7f, 0.7f);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(2.0f, 2.0f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(0.8);
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void mipmapped_floor(void)
{
    glBindTexture(GL_TEXTURE_3D, names[1]);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(60.0, 2.0, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glViewport(0, 0, 250, 125);
    glBegin(GL_QUADS);
    glTexCoord3f(0.0f, 0.0f, 0.0f); glVertex3f(-4.0f, -1.0f, -1.0f);
    glTexCoord3f(6.0f, 0.0f, 0.0f); glVertex3f(4.0f, -1.0f, -1.0f);
    glTexCoord3f(6.0f, 40.0f, 7.0f); glVertex3f(4.0f, -1.0f, -60.0f);
    glTexCoord3f(0.0f, 40.0f, 7.0f); glVertex3f(-4.0f, -1.0f, -60.0f);
    glEnd();
    glViewport(0, 0, 500, 250);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 4.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_3D);
    top_row();
    solid_cube();
    glBindTexture(GL_TEXTURE_3D, names[2]);
    quad(4.05f, 2.05f, 0.0f, 1.0f);
    glBindTexture(GL_TEXTURE_3D, names[3]);
    /* Slice 5 gets the framebuffer's pixels at (10, 195), the top row's first quad. */
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 2, 2, 5, 10, 195, 12, 12);
    quad(5.05f, 2.05f, 0.0f, 1.0f);
    quad(6.05f, 2.05f, 0.69f, 0.69f);
    mipmapped_floor();
    glDisable(GL_TEXTURE_3D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 250);
    glutCreateWindow("tex_3d");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
