/* line_stipple: glLineStipple with GL_LINE_STIPPLE. Several patterns and
 * repeat factors on GL_LINES (the pattern restarts at each line), a
 * GL_LINE_STRIP and a GL_LINE_LOOP (it carries on from segment to segment),
 * all at width 1 and again at width 3, smooth colours, plus a stippled
 * polygon outline (glPolygonMode GL_LINE). */
#include <GL/glut.h>

static const GLushort patterns[] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47, 0x0101};
static const GLint factors[] = {1, 2, 1, 3, 4};

static void rows(float x0, float width)
{
    int i;
    glLineWidth(width);
    for (i = 0; i < 5; i++) {
        float y = 1.35f - i * 0.17f;
        glLineStipple(factors[i], patterns[i]);
        glBegin(GL_LINES);
        glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(x0, y);
        glColor3f(0.2f, 0.6f, 1.0f); glVertex2f(x0 + 1.3f, y + 0.05f);
        glColor3f(1.0f, 1.0f, 0.2f); glVertex2f(x0 + 0.05f, y - 0.07f);
        glVertex2f(x0 + 0.6f, y - 0.09f);
        glEnd();
    }
}

static void strips(float x0, float width)
{
    glLineWidth(width);
    glLineStipple(2, 0x33FF);
    glBegin(GL_LINE_STRIP);
    glColor3f(0.3f, 1.0f, 0.3f);
    glVertex2f(x0, -0.05f);
    glVertex2f(x0 + 0.4f, -0.45f);
    glColor3f(1.0f, 0.3f, 1.0f);
    glVertex2f(x0 + 0.7f, -0.02f);
    glVertex2f(x0 + 1.25f, -0.4f);
    glEnd();
    glLineStipple(1, 0x3F07);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(x0 + 0.05f, -0.6f);
    glVertex2f(x0 + 0.65f, -0.55f);
    glColor3f(0.2f, 0.8f, 1.0f);
    glVertex2f(x0 + 0.55f, -1.05f);
    glVertex2f(x0 + 0.1f, -0.95f);
    glEnd();
    /* A stippled outline of a polygon: the stipple starts at the polygon and
     * runs on along its edges. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x0FFF);
    glColor3f(1.0f, 0.6f, 0.1f);
    glBegin(GL_POLYGON);
    glVertex2f(x0 + 0.75f, -0.65f);
    glVertex2f(x0 + 1.25f, -0.7f);
    glVertex2f(x0 + 1.3f, -1.2f);
    glVertex2f(x0 + 0.85f, -1.4f);
    glVertex2f(x0 + 0.7f, -1.0f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void display(void)
{
    GLint pattern, repeat;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_STIPPLE);
    rows(-1.43f, 1.0f);
    rows(0.07f, 3.0f);
    strips(-1.43f, 1.0f);
    strips(0.07f, 3.0f);
    glLineStipple(7, 0xBEEF);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &pattern);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &repeat);
    glDisable(GL_LINE_STIPPLE);
    if (pattern != 0xBEEF || repeat != 7) {
        glColor3f(1.0f, 0.0f, 0.0f);
        glRectf(-1.5f, 1.45f, 1.5f, 1.5f);
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(300, 300);
    glutCreateWindow("line stipple");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
