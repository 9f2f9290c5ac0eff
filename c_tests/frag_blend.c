/* frag_blend: glBlendFunc with several factor pairs. Each of the six cells
 * draws an opaque smooth background, then two overlapping translucent quads
 * with one factor pair: (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), (ONE, ONE),
 * (DST_COLOR, ZERO), (SRC_ALPHA_SATURATE, ONE), (ONE_MINUS_DST_COLOR,
 * ONE_MINUS_SRC_COLOR), (ZERO, SRC_COLOR). The bottom row adds a blended
 * smooth-shaded fan, blended lines and points, and constant-colour factors. */
#include <GL/glut.h>
#include <math.h>

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0);
    glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

static void background(float x0, float y0, float x1, float y1)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.2, 0.3, 0.8, 1.0); glVertex2f(x0, y0);
    glColor4f(0.9, 0.9, 0.1, 0.2); glVertex2f(x1, y0);
    glColor4f(0.1, 0.7, 0.3, 0.6); glVertex2f(x1, y1);
    glColor4f(0.6, 0.1, 0.5, 0.9); glVertex2f(x0, y1);
    glEnd();
}

static void cell(int i, GLenum src, GLenum dst)
{
    float x0 = -1.0f + (i % 3) * (2.0f / 3.0f);
    float y0 = 1.0f - (i / 3 + 1) * (2.0f / 3.0f);
    float w = 2.0f / 3.0f;
    background(x0 + 0.02f, y0 + 0.02f, x0 + w - 0.02f, y0 + w - 0.02f);
    glEnable(GL_BLEND);
    glBlendFunc(src, dst);
    glColor4f(1.0, 0.2, 0.1, 0.6);
    quad(x0 + 0.08f, y0 + 0.08f, x0 + 0.45f, y0 + 0.45f);
    glColor4f(0.1, 0.8, 0.9, 0.35);
    quad(x0 + 0.25f, y0 + 0.2f, x0 + 0.6f, y0 + 0.58f);
    glColor4f(0.9, 0.9, 0.9, 0.5);
    quad(x0 + 0.15f, y0 + 0.3f, x0 + 0.35f, y0 + 0.62f);
}

static void bottom_row(void)
{
    int i;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(1.0, 1.0, 1.0, 0.9); glVertex2f(-0.65, -0.65);
    for (i = 0; i <= 8; i++) {
        float a = i * 0.785398f;
        glColor4f(i & 1 ? 1.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 1.0 : 0.2, 0.1f * i);
        glVertex2f(-0.65f + 0.3f * cosf(a), -0.65f + 0.3f * sinf(a));
    }
    glEnd();
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glColor4f(1.0, 0.5, 0.0, 0.5); glVertex2f(-0.3, -0.95); glVertex2f(0.3, -0.4);
    glColor4f(0.0, 0.5, 1.0, 0.7); glVertex2f(-0.3, -0.4); glVertex2f(0.3, -0.95);
    glEnd();
    glPointSize(5.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glColor4f(1.0, 1.0, 0.0, 0.125f * i);
        glVertex2f(-0.25f + 0.07f * i, -0.35f);
    }
    glEnd();
    glBlendColor(0.3, 0.6, 0.9, 0.4);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
    glColor4f(0.9, 0.8, 0.2, 1.0);
    quad(0.4, -0.95, 0.9, -0.45);
    glBlendFunc(GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA);
    glColor4f(0.2, 0.8, 0.9, 1.0);
    quad(0.6, -0.8, 0.95, -0.35);
}

static void display(void)
{
    glClearColor(0.3, 0.3, 0.3, 0.5);
    glClear(GL_COLOR_BUFFER_BIT);
    cell(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    cell(1, GL_ONE, GL_ONE);
    cell(2, GL_DST_COLOR, GL_ZERO);
    cell(3, GL_SRC_ALPHA_SATURATE, GL_ONE);
    cell(4, GL_ONE_MINUS_DST_COLOR, GL_ONE_MINUS_SRC_COLOR);
    cell(5, GL_ZERO, GL_SRC_COLOR);
    background(-1.0, -1.0, 1.0, -0.34);
    bottom_row();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA);
    glutInitWindowSize(256, 256);
    glutCreateWindow("blend");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
