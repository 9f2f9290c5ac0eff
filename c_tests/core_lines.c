/* core_lines: GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP at glLineWidth 1, 2 and
 * 3 with smooth colour along each line: slopes in every octant, horizontal,
 * vertical and diagonal lines, line ends on pixel centres, and one flat
 * shaded strip (a segment takes its second vertex's colour). */
#include <GL/glut.h>
#include <math.h>

static void star(float cx, float cy, float r)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        float a = 2.0 * M_PI * i / 16.0 + 0.1;
        glColor3f(1.0, 1.0, 1.0);
        glVertex2f(cx, cy);
        glColor3f(0.5 + 0.5 * cos(a), 0.5 + 0.5 * sin(a), 1.0 - i / 16.0);
        glVertex2f(cx + r * cos(a), cy + r * sin(a));
    }
    glEnd();
}

static void zigzag(float x0, float y0)
{
    int i;
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(i / 7.0, 1.0 - i / 7.0, (i % 2) ? 1.0 : 0.0);
        glVertex2f(x0 + i * 12.0, y0 + ((i % 2) ? 30.0 : 0.0));
    }
    glEnd();
}

static void loop(float cx, float cy, float r)
{
    int i;
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        float a = 2.0 * M_PI * i / 5.0;
        glColor3f((i & 1) != 0, (i & 2) != 0, (i & 4) == 0);
        glVertex2f(cx + r * cos(a), cy + r * sin(a));
    }
    glEnd();
}

static void display(void)
{
    int w;
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    for (w = 1; w <= 3; w++) {
        float x = 45.0 + (w - 1) * 85.0;
        glLineWidth((float)w);
        star(x, 210.0, 38.0);
        zigzag(x - 42.0, 120.0);
        loop(x, 70.0, 30.0);
    }

    /* axis-aligned lines exactly through pixel centres and on pixel edges */
    glLineWidth(1.0);
    glBegin(GL_LINES);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(5.5, 5.5);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(120.5, 5.5);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(5.0, 12.0);
    glColor3f(0.0, 1.0, 1.0); glVertex2f(120.0, 12.0);
    glColor3f(1.0, 0.0, 1.0); glVertex2f(250.5, 5.5);
    glColor3f(1.0, 1.0, 1.0); glVertex2f(250.5, 60.5);
    glEnd();

    glShadeModel(GL_FLAT);
    glLineWidth(2.0);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0, 0.0, 0.0); glVertex2f(140.0, 8.0);
    glColor3f(0.0, 1.0, 0.0); glVertex2f(170.0, 25.0);
    glColor3f(0.0, 0.0, 1.0); glVertex2f(200.0, 8.0);
    glColor3f(1.0, 1.0, 0.0); glVertex2f(235.0, 30.0);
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
    glutInitWindowSize(256, 256);
    glutCreateWindow("lines");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
