/* font_bitmap: every GLUT bitmap font draws the printable ASCII range with glutBitmapCharacter
 * and glutBitmapString (with a newline), coloured by the raster colour, placed with
 * glutBitmapWidth/glutBitmapLength/glutBitmapHeight, over a lit and depth-tested background;
 * the program's unpack alignment survives the glyphs. */
#include <GL/glut.h>
#include <stdio.h>

static void *const fonts[7] = {
    GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
    GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
    GLUT_BITMAP_HELVETICA_18,
};

static void display(void)
{
    int f, c, y = 440;
    char line[64];
    GLint alignment = 0;
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    for (f = 0; f < 7; f++) {
        void *font = fonts[f];
        int height = glutBitmapHeight(font);
        glColor3f(0.4f + 0.1f * f, 1.0f - 0.1f * f, 0.5f);
        glRasterPos2i(4, y);
        for (c = 32; c < 80; c++)
            glutBitmapCharacter(font, c);
        y -= height;
        glRasterPos2i(4, y);
        for (c = 80; c < 127; c++)
            glutBitmapCharacter(font, c);
        y -= height;
        /* the string's width measured two ways, underlined with a rectangle */
        sprintf(line, "font %d: %d px", f, glutBitmapLength(font, (const unsigned char *)"Hello, GLUT"));
        glRasterPos2i(4, y);
        glutBitmapString(font, (const unsigned char *)line);
        glColor3f(1, 1, 0);
        glRecti(300, y, 300 + glutBitmapLength(font, (const unsigned char *)"Hello, GLUT"), y - 1);
        glRasterPos2i(300, y + 1);
        glutBitmapString(font, (const unsigned char *)"Hello, GLUT");
        glRecti(300, y + height / 2, 300 + glutBitmapWidth(font, 'W'), y + height / 2 + 1);
        y -= height + 4;
    }
    /* a two-line string: the second line starts under the first */
    glColor3f(1, 0.5f, 0.5f);
    glRasterPos2i(420, 100);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"first line\nsecond\nthird");
    /* a raster position moved off the left edge by glBitmap stays valid */
    glRasterPos2i(2, 20);
    glBitmap(0, 0, 0, 0, -20, 0, NULL);
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"clipped on the left");
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glColor3f(alignment == 8 ? 0 : 1, alignment == 8 ? 1 : 0, 0);
    glRecti(600, 0, 640, 20);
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
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(640, 460);
    glutCreateWindow("font_bitmap");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
