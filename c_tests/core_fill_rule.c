/* core_fill_rule: which pixels a polygon covers. glOrtho(0, W, 0, H) makes
 * one unit one pixel, so:
 *  - rectangles whose edges pass exactly through pixel centres (x.5),
 *  - rectangles on pixel corners (integers) that share edges with
 *    neighbours of another colour (no gaps, no double coverage),
 *  - pairs of triangles sharing a diagonal through pixel centres,
 *  - a fan of 64 thin flat-coloured triangles around a centre on a pixel
 *    centre, and one around a pixel corner,
 *  - tiny triangles smaller than a pixel.
 * Colours alternate so every pixel's owner is visible. */
#include <GL/glut.h>
#include <math.h>

static void fan(float cx, float cy, float r, int n)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < n; i++) {
        float a0 = 2.0 * M_PI * i / n, a1 = 2.0 * M_PI * (i + 1) / n;
        switch (i % 4) {
        case 0: glColor3f(1.0, 0.2, 0.2); break;
        case 1: glColor3f(0.2, 1.0, 0.2); break;
        case 2: glColor3f(0.3, 0.3, 1.0); break;
        default: glColor3f(1.0, 1.0, 1.0); break;
        }
        glVertex2f(cx, cy);
        glVertex2f(cx + r * cos(a0), cy + r * sin(a0));
        glVertex2f(cx + r * cos(a1), cy + r * sin(a1));
    }
    glEnd();
}

static void display(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    /* rectangles with edges through pixel centres */
    glColor3f(1.0, 1.0, 0.0);
    glRectf(2.5, 2.5, 6.5, 6.5);
    glColor3f(0.0, 1.0, 1.0);
    glRectf(6.5, 2.5, 10.5, 6.5);     /* shares the x = 6.5 edge */
    glColor3f(1.0, 0.0, 1.0);
    glRectf(2.5, 6.5, 10.5, 8.5);     /* shares the y = 6.5 edge */

    /* a checkerboard of integer-cornered rectangles with shared edges */
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            if ((i + j) & 1) glColor3f(1.0, 1.0, 1.0);
            else glColor3f(0.8, 0.0, 0.0);
            glRectf(14.0 + i * 3, 2.0 + j * 3, 17.0 + i * 3, 5.0 + j * 3);
        }

    /* half-pixel checkerboard: every edge through pixel centres */
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            if ((i + j) & 1) glColor3f(0.0, 0.0, 1.0);
            else glColor3f(1.0, 0.6, 0.0);
            glRectf(42.5 + i * 3, 2.5 + j * 3, 45.5 + i * 3, 5.5 + j * 3);
        }

    /* two triangles sharing a diagonal that passes through pixel centres */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(70.5, 2.5); glVertex2f(90.5, 2.5); glVertex2f(90.5, 22.5);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(70.5, 2.5); glVertex2f(90.5, 22.5); glVertex2f(70.5, 22.5);
    /* and a shallow-slope shared edge */
    glColor3f(0.0, 0.5, 1.0);
    glVertex2f(94.0, 2.0); glVertex2f(124.0, 9.5); glVertex2f(94.0, 24.0);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(124.0, 9.5); glVertex2f(124.0, 24.0); glVertex2f(94.0, 24.0);
    glEnd();

    /* fans of many thin triangles */
    fan(32.5, 64.5, 28.0, 64);   /* centre on a pixel centre */
    fan(96.0, 64.0, 28.0, 64);   /* centre on a pixel corner */

    /* sub-pixel triangles along a row */
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 30; i++) {
        float x = 4.0 + i * 4.1, y = 110.0 + (i % 5) * 0.2;
        glColor3f(1.0, (i % 2) ? 1.0 : 0.3, 0.3);
        glVertex2f(x, y); glVertex2f(x + 0.9, y + 0.2); glVertex2f(x + 0.3, y + 0.8);
    }
    glEnd();

    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(128, 128);
    glutCreateWindow("fill rule");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
