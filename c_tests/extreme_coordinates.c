/* extreme_coordinates: positions where floating point is weakest, one 64x64 panel each
 * (left to right, top to bottom), every panel with its own viewport, scissor box and
 * projection, unlit and smooth shaded:
 *  1 object coordinates of 1e30 under glScalef(1e-30)      2 1e-30 under glScalef(1e30)
 *  3 w = 1e-6 (x, y, z scaled to match)                   4 w = -1 (all negative: nothing) and a
 *                                                            triangle with w of both signs
 *  5 perspective: a triangle crossing the near plane,      6 a vertex exactly on the eye plane
 *    a vertex 50 units behind the eye                        (w = 0) and one behind it
 *  7 triangles reaching 1e7 and 1e20 outside the view      8 slivers 0.1, 0.01 and 0.001 pixel wide
 *  9 near/far 1e-6 (glFrustum 1e-3 .. 1e3): two planes   10 a 16384x16384 viewport (the largest)
 *    10 units away, 0.05 apart, crossing each other          centred on a 64x64 panel
 * 11 colours above 1 and below 0 (clamped before          12 glVertex2d with 1e300: infinite as a
 *    interpolation) on a smooth quad                         float; the rest of the panel draws */
#include <GL/glut.h>
#include <math.h>

#define PANEL 64
#define COLUMNS 4

static void panel(int k)
{
    int x = k % COLUMNS * PANEL, y = (2 - k / COLUMNS) * PANEL;
    glViewport(x, y, PANEL, PANEL);
    glScissor(x, y, PANEL, PANEL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void rgb_triangle(double scale, double w)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex4d(-0.8 * scale * w, -0.7 * scale * w, 0, w);
    glColor3f(0, 1, 0); glVertex4d(0.9 * scale * w, -0.5 * scale * w, 0, w);
    glColor3f(0, 0, 1); glVertex4d(-0.1 * scale * w, 0.85 * scale * w, 0, w);
    glEnd();
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 100);
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    panel(0);
    glScalef(1e-30f, 1e-30f, 1e-30f);
    rgb_triangle(1e30, 1);

    panel(1);
    glScalef(1e30f, 1e30f, 1e30f);
    rgb_triangle(1e-30, 1);

    panel(2);
    rgb_triangle(1, 1e-6);

    panel(3);
    glTranslatef(0, 0.45f, 0);
    glScalef(1, 0.5f, 1);
    rgb_triangle(1, -1);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex4f(-0.9f, -0.9f, 0, 1);
    glColor3f(0, 1, 1); glVertex4f(0.9f, -0.9f, 0, 1);
    glColor3f(1, 0, 1); glVertex4f(0.2f, 0.1f, 0, -1);
    glEnd();

    panel(4);
    perspective();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.5f, -0.4f, -2);
    glColor3f(0, 1, 0); glVertex3f(0.6f, -0.3f, -1);
    glColor3f(0, 0, 1); glVertex3f(0.1f, 0.2f, 50);
    glEnd();

    panel(5);
    perspective();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(-0.5f, -0.5f, -1);
    glColor3f(0, 1, 1); glVertex3f(0.5f, -0.5f, -1);
    glColor3f(1, 0, 1); glVertex3f(0.3f, 0.4f, 0);
    glColor3f(1, 0.5f, 0); glVertex3f(-0.6f, 0.1f, -1);
    glColor3f(0, 0.5f, 1); glVertex3f(-0.2f, 0.6f, -1);
    glColor3f(0.5f, 1, 0); glVertex3f(-0.3f, 0.5f, 0.5f);
    glEnd();

    panel(6);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.3f);
    glColor3f(0, 1, 0); glVertex2f(1e7f, -0.2f);
    glColor3f(0, 0, 1); glVertex2f(-0.8f, 1e7f);
    glColor3f(1, 1, 1); glVertex2f(0.9f, 0.9f);
    glColor3f(1, 0, 1); glVertex2f(-1e20f, 0.5f);
    glColor3f(1, 1, 0); glVertex2f(0.8f, -1e20f);
    glEnd();

    panel(7);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++) {
        float y = -0.6f + 0.6f * i, width = 0.1f / (float)pow(10, i) * (2.0f / PANEL);
        glColor3f(1, 1, 1); glVertex2f(-0.95f, y);
        glColor3f(1, 0, 0); glVertex2f(0.95f, y + 0.13f);
        glColor3f(0, 1, 0); glVertex2f(0.95f, y + 0.13f + width);
    }
    glColor3f(0, 1, 1); glVertex2f(-0.7f, -0.95f);
    glColor3f(0, 1, 1); glVertex2f(-0.7f + 0.0005f, 0.95f);
    glColor3f(1, 1, 0); glVertex2f(-0.7f + 0.03f, 0.95f);
    glEnd();

    panel(8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1e-3, 1e-3, -1e-3, 1e-3, 1e-3, 1e3);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(1, 0.3f, 0.3f);
    glVertex3f(-10, -10, -10.05f); glVertex3f(10, -10, -10.05f);
    glVertex3f(10, 10, -10.05f); glVertex3f(-10, 10, -10.05f);
    glColor3f(0.3f, 0.3f, 1);
    glVertex3f(-10, -10, -9.9f); glVertex3f(10, -10, -10.2f);
    glVertex3f(10, 10, -10.2f); glVertex3f(-10, 10, -9.9f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    panel(9);
    glViewport(2 * PANEL - 8192 + PANEL / 2, PANEL - 8192 + PANEL / 2, 16384, 16384);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.003f, -0.0035f);
    glColor3f(0, 1, 0); glVertex2f(0.0035f, -0.002f);
    glColor3f(0, 0, 1); glVertex2f(0.0f, 0.0038f);
    glColor3f(1, 1, 1); glVertex2f(-0.9f, -0.9f);
    glColor3f(1, 1, 0); glVertex2f(0.9f, -0.9f);
    glColor3f(0, 1, 1); glVertex2f(0.0f, -0.0039f);
    glEnd();

    panel(10);
    glBegin(GL_QUADS);
    glColor3f(2, -1, 0.5f); glVertex2f(-0.9f, -0.9f);
    glColor3f(-3, 4, 1e6f); glVertex2f(0.9f, -0.9f);
    glColor3f(0.5f, 0.5f, -1e6f); glVertex2f(0.9f, 0.9f);
    glColor4f(1.5f, 0.25f, 0.75f, -2); glVertex2f(-0.9f, 0.9f);
    glEnd();

    panel(11);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex2d(-0.9, -0.9); glVertex2d(1e300, -0.9); glVertex2d(-0.9, 0.9);
    glColor3f(0, 0.5f, 1); glVertex2d(-0.9, -0.9); glVertex2d(0.9, -0.9); glVertex2d(0.9, 0.2);
    glEnd();

    glDisable(GL_SCISSOR_TEST);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(COLUMNS * PANEL, 3 * PANEL);
    glutCreateWindow("extreme coordinates");
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
