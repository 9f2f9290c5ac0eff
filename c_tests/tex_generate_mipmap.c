/* tex_generate_mipmap: GL_GENERATE_MIPMAP (GL 1.4). Each texture has the parameter set before
 * its base level is given, so every level after the base is made from it; the panels show
 * single levels (GL_TEXTURE_MIN_LOD = GL_TEXTURE_MAX_LOD = the level, nearest filtering, each
 * texel magnified) and whole chains on a receding plane (GL_LINEAR_MIPMAP_LINEAR):
 * - row 1: levels 1, 2, 3 and 4 of a 32x32 texture of random texels (the 2x2 averages, and
 *   their rounding, as softpipe's blit rounds them);
 * - row 2: levels 1 and 2 of a 13x7 texture (odd sizes: the texels at the sample points of
 *   the blit, not box sums), levels 1 and 2 of a GL_LUMINANCE_ALPHA texture, regenerated after
 *   a glTexSubImage2D of its base level;
 * - row 3: a texture whose base level is level 1 (GL_TEXTURE_BASE_LEVEL 1, MAX_LEVEL 3: level
 *   0 is given first and generates nothing), level 3 shown; a texture copied from the window
 *   with glCopyTexImage2D and changed by glCopyTexSubImage2D, level 2 shown; a 1D texture's
 *   level 2 on a strip;
 * - below: the random texture and a checkerboard on a floor receding to the horizon. */
#include <GL/glut.h>

static GLubyte texels[64 * 64 * 4];
static GLuint names[6];

static void fill_random(unsigned seed, int count)
{
    int i;
    for (i = 0; i < count; i++) {
        seed = seed * 1103515245u + 12345u;
        texels[i] = (GLubyte)(seed >> 16);
    }
}

static void fill_checker(int size)
{
    int x, y;
    for (y = 0; y < size; y++)
        for (x = 0; x < size; x++) {
            GLubyte *t = texels + 4 * (y * size + x);
            int on = ((x / 4) + (y / 4)) % 2;
            t[0] = on ? 240 : 20;
            t[1] = on ? 200 : 60;
            t[2] = on ? 40 : 180;
            t[3] = 255;
        }
}

static void generating(GLenum target, GLuint name)
{
    glBindTexture(target, name);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_GENERATE_MIPMAP, GL_TRUE);
}

static void init(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(6, names);
    glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);

    generating(GL_TEXTURE_2D, names[0]);
    fill_random(7, 32 * 32 * 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_2D, names[1]);
    fill_random(99, 13 * 7 * 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 13, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_2D, names[2]);
    fill_random(5, 16 * 16 * 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    fill_random(6, 6 * 5 * 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 9, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_2D, names[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    fill_random(11, 32 * 32 * 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    fill_random(12, 32 * 32 * 4);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_1D, names[4]);
    fill_random(3, 24 * 4);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 24, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_2D, names[5]);
    fill_checker(64);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

/* The window's lower left, drawn for glCopyTexImage2D: four coloured quadrants and a stripe. */
static void draw_copy_source(void)
{
    glDisable(GL_TEXTURE_2D);
    glColor3ub(250, 30, 30); glRecti(0, 0, 16, 16);
    glColor3ub(30, 250, 30); glRecti(16, 0, 32, 16);
    glColor3ub(30, 30, 250); glRecti(0, 16, 16, 32);
    glColor3ub(250, 250, 30); glRecti(16, 16, 32, 32);
    glColor3ub(255, 255, 255); glRecti(5, 0, 7, 32);
}

static void copied_texture(void)
{
    generating(GL_TEXTURE_2D, names[0] + 100);
    draw_copy_source();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 32, 32, 0);
    glColor3ub(0, 0, 0); glRecti(0, 0, 8, 8);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 20, 20, 0, 0, 8, 8);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* One level of the bound texture, magnified on a square. */
static void show_level(GLenum target, int level, float x, float y, float size)
{
    glTexParameterf(target, GL_TEXTURE_MIN_LOD, (float)level);
    glTexParameterf(target, GL_TEXTURE_MAX_LOD, (float)level);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glEnable(target);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(x, y);
    glTexCoord2f(1, 0); glVertex2f(x + size, y);
    glTexCoord2f(1, 1); glVertex2f(x + size, y + (target == GL_TEXTURE_1D ? 12 : size));
    glTexCoord2f(0, 1); glVertex2f(x, y + (target == GL_TEXTURE_1D ? 12 : size));
    glEnd();
    glDisable(target);
}

static void floor_plane(GLuint name, float x0, float x1)
{
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000.0f);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(40.0, 2.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0.0f, -1.5f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(x0, 0, -1.5f);
    glTexCoord2f(4, 0); glVertex3f(x1, 0, -1.5f);
    glTexCoord2f(4, 40); glVertex3f(x1, 0, -60.0f);
    glTexCoord2f(0, 40); glVertex3f(x0, 0, -60.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);
}

static void display(void)
{
    int level;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    copied_texture();
    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glBindTexture(GL_TEXTURE_2D, names[0]);
    for (level = 1; level <= 4; level++)
        show_level(GL_TEXTURE_2D, level, 4 + 63 * (level - 1), 196, 56);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    show_level(GL_TEXTURE_2D, 1, 4, 136, 56);
    show_level(GL_TEXTURE_2D, 2, 67, 136, 56);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    show_level(GL_TEXTURE_2D, 1, 130, 136, 56);
    show_level(GL_TEXTURE_2D, 2, 193, 136, 56);
    glBindTexture(GL_TEXTURE_2D, names[3]);
    show_level(GL_TEXTURE_2D, 3, 4, 76, 56);
    glBindTexture(GL_TEXTURE_2D, names[0] + 100);
    show_level(GL_TEXTURE_2D, 2, 67, 76, 56);
    glBindTexture(GL_TEXTURE_1D, names[4]);
    show_level(GL_TEXTURE_1D, 2, 130, 100, 120);

    glViewport(0, 0, 256, 128);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    floor_plane(names[0], -3.0f, 0.0f);
    floor_plane(names[5], 0.0f, 3.0f);
    glViewport(0, 0, 256, 256);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_generate_mipmap");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
