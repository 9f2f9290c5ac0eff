/* tex_mipmap_plane: a floor receding to the horizon under gluPerspective, textured with a
 * mipmapped checkerboard whose levels are given one by one (each level its own colour tint,
 * so the level chosen per 2x2 quad shows), once for each minification filter: four strips,
 * GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR and
 * GL_LINEAR_MIPMAP_LINEAR, magnified with GL_LINEAR close to the eye; then gluBuild2DMipmaps
 * builds the levels of a second texture for a wall at the back. Gaps between the strips keep
 * each pixel's filter from hanging on which of two strips the fill rule gives a shared edge. */
#include <GL/glut.h>

static GLuint names[2];

static void level_image(int level, int size)
{
    static GLubyte image[64 * 64 * 3];
    static const GLubyte tint[7][3] = { {255, 255, 255}, {255, 80, 80}, {80, 255, 80}, {80, 80, 255}, {255, 255, 80}, {255, 80, 255}, {80, 255, 255} };
    int i, j;
    for (i = 0; i < size; i++) {
        for (j = 0; j < size; j++) {
            int on = ((i * 8 / size) + (j * 8 / size)) % 2 || size < 8;
            GLubyte *p = image + 3 * (i * size + j);
            p[0] = on ? tint[level][0] : tint[level][0] / 5;
            p[1] = on ? tint[level][1] : tint[level][1] / 5;
            p[2] = on ? tint[level][2] : tint[level][2] / 5;
        }
    }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
}

static void init(void)
{
    int level, size;
    static GLubyte wall[32][48][4];
    int i, j;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    for (level = 0, size = 64; size >= 1; level++, size /= 2)
        level_image(level, size);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (i = 0; i < 32; i++)
        for (j = 0; j < 48; j++) {
            wall[i][j][0] = (GLubyte)(j * 5);
            wall[i][j][1] = (GLubyte)(((i / 4) + (j / 4)) % 2 ? 220 : 30);
            wall[i][j][2] = (GLubyte)(i * 8);
            wall[i][j][3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, names[1]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 48, 32, GL_RGBA, GL_UNSIGNED_BYTE, wall);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void strip(GLenum filter, float x0, float x1)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(x0, -1.07, -1.5);
    glTexCoord2f(2.0, 0.0); glVertex3f(x1, -1.07, -1.5);
    glTexCoord2f(2.0, 40.0); glVertex3f(x1, -1.07, -60.0);
    glTexCoord2f(0.0, 40.0); glVertex3f(x0, -1.07, -60.0);
    glEnd();
}

static void display(void)
{
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 4.0 / 3.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    strip(GL_NEAREST_MIPMAP_NEAREST, -2.0, -1.1);
    strip(GL_LINEAR_MIPMAP_NEAREST, -1.0, -0.1);
    strip(GL_NEAREST_MIPMAP_LINEAR, 0.0, 0.9);
    strip(GL_LINEAR_MIPMAP_LINEAR, 1.0, 1.9);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(-3.0, 0.2, -12.0);
    glTexCoord2f(1.0, 0.0); glVertex3f(3.0, 0.2, -12.0);
    glTexCoord2f(1.0, 1.0); glVertex3f(3.0, 3.0, -8.0);
    glTexCoord2f(0.0, 1.0); glVertex3f(-3.0, 3.0, -8.0);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("tex_mipmap_plane");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
