/* raster_bitmap: glBitmap at glRasterPos2i/2f/3f/4f positions, the origin and move arguments
 * (the raster position advances; a clipped one stops drawing), lit raster colours, the raster
 * colour latched at glRasterPos time, depth-tested bitmaps at the raster z, unpack alignment,
 * row length, skip pixels/rows and LSB-first. */
#include <GL/glut.h>

/* an 8x8 arrow, bottom row first */
static const GLubyte arrow[8] = { 0x18, 0x18, 0x18, 0x18, 0xFF, 0x7E, 0x3C, 0x18 };
/* a 12x6 frame, two bytes a row */
static const GLubyte frame[12] = { 0xFF, 0xF0, 0x80, 0x10, 0x9F, 0x90, 0x9F, 0x90, 0x80, 0x10, 0xFF, 0xF0 };
/* a 16-pixel-wide image of which rows 1..4, columns 3..12 are drawn */
static const GLubyte wide[12] = { 0x00, 0x00, 0xAA, 0xAA, 0x55, 0x55, 0xF0, 0x0F, 0x0F, 0xF0, 0x00, 0x00 };

static void display(void)
{
    int i;
    GLfloat light_pos[4] = { 0, 0, 1, 0 };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* a row of arrows, each move advancing the raster position */
    glColor3f(1, 1, 0);
    glRasterPos2i(10, 10);
    for (i = 0; i < 8; i++)
        glBitmap(8, 8, 0, 0, 10 + i, i % 3, arrow);
    /* origins: the arrow's centre at the raster position */
    glColor3f(0, 1, 1);
    glRasterPos2f(30.4f, 40.6f);
    glBitmap(8, 8, 4, 4, 0, 0, arrow);
    glRasterPos3f(60.5f, 40.5f, 0.0f);
    glBitmap(8, 8, 4.5f, 3.5f, 0, 0, arrow);
    glRasterPos4f(90.0f, 40.0f, 0.0f, 1.0f);
    glBitmap(12, 6, -2, -2, 0, 0, frame);
    /* the colour is the one current at glRasterPos */
    glColor3f(1, 0, 0);
    glRasterPos2i(120, 40);
    glColor3f(0, 0, 1);
    glBitmap(12, 6, 0, 0, 0, 0, frame);
    /* null bitmap: only moves */
    glRasterPos2i(150, 40);
    glBitmap(0, 0, 0, 0, 20, 0, NULL);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);

    /* lit raster colour */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0.6f, 0, 0.8f);
    glRasterPos2i(10, 70);
    glBitmap(12, 6, 0, 0, 0, 0, frame);
    glDisable(GL_LIGHTING);

    /* depth: a square at z = 0 hides a bitmap behind it (z = 0.5 in ortho) but not one in front */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    glRectf(40, 60, 120, 90);
    glColor3f(1, 0, 1);
    glRasterPos3f(50, 70, -0.5f);
    glBitmap(12, 6, 0, 0, 0, 0, frame);
    glRasterPos3f(80, 70, 0.5f);
    glBitmap(12, 6, 0, 0, 0, 0, frame);
    glDisable(GL_DEPTH_TEST);

    /* unpack state: row length 16, skip 3 pixels and 1 row, LSB first, alignment 2 */
    glColor3f(0, 1, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glRasterPos2i(10, 110);
    glBitmap(10, 4, 0, 0, 0, 0, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glRasterPos2i(30, 110);
    glBitmap(10, 4, 0, 0, 0, 0, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glRasterPos2i(50, 110);
    glBitmap(12, 6, 0, 0, 0, 0, frame);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* partly off the window, then advancing past the edge keeps it valid (glBitmap moves are
     * not clipped); an invalid position (glRasterPos outside) draws nothing */
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(250, 140);
    glBitmap(8, 8, 0, 0, 20, 0, arrow);
    glBitmap(8, 8, 0, 0, -40, 0, arrow);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glRasterPos2i(300, 150);
    glBitmap(8, 8, 0, 0, -100, 0, arrow);
    glBitmap(8, 8, 0, 0, 0, 0, arrow);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 160);
    glutCreateWindow("raster_bitmap");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
