/* hostile_long_primitives: primitives of tens of thousands of vertices, which glint draws in
 * parts of bounded length: every glBegin mode, an array draw and an evaluator mesh, filled,
 * outlined, flat and smooth, with glMaterial and edge flags changing inside. Each panel is
 * one primitive. (No line stipple and no outlined strips: with sub-pixel segments glint
 * already differs from softpipe there, in parts or not.) */
#include <GL/glut.h>
#include <math.h>

#define SIZE 256
#define LONG 20011 /* vertices: several parts, and not a multiple of any primitive's size */

static GLfloat array[LONG][2];

/* Point k of n on a spiral in the panel (px, py) of a 4 x 4 grid over [-1, 1]. */
static void spiral(int k, int n, int px, int py, float turns, GLfloat out[2])
{
    float t = (float)k / n, a = 6.2831853f * turns * t, r = 0.05f + 0.19f * t;
    out[0] = -0.75f + 0.5f * px + r * cosf(a);
    out[1] = -0.75f + 0.5f * py + r * sinf(a);
}

static void colour(int k)
{
    glColor3f((k % 7) / 6.0f, (k % 13) / 12.0f, 1.0f - (k % 5) / 4.0f);
}

static void panel(GLenum mode, int px, int py, float turns)
{
    GLfloat p[2];
    int k;
    glBegin(mode);
    for (k = 0; k < LONG; k++) {
        spiral(k, LONG, px, py, turns, p);
        colour(k);
        glEdgeFlag(k % 3 != 0);
        glVertex2fv(p);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

/* A polygon: a disc of LONG vertices round its centre. */
static void disc(int px, int py)
{
    int k;
    glBegin(GL_POLYGON);
    for (k = 0; k < LONG; k++) {
        float a = 6.2831853f * k / LONG;
        colour(k / 500);
        glEdgeFlag(k % 4000 < 3000);
        glVertex2f(-0.75f + 0.5f * px + 0.2f * cosf(a), -0.75f + 0.5f * py + 0.2f * sinf(a));
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void display(void)
{
    static const GLenum modes[] = { GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP };
    static const GLfloat patch[4][4][3] = {
        { { -1, -1, 0 }, { -0.3f, -1, 0.5f }, { 0.3f, -1, -0.5f }, { 1, -1, 0 } },
        { { -1, -0.3f, 0.5f }, { -0.3f, -0.3f, 1 }, { 0.3f, -0.3f, 0 }, { 1, -0.3f, 0.5f } },
        { { -1, 0.3f, -0.5f }, { -0.3f, 0.3f, 0 }, { 0.3f, 0.3f, 1 }, { 1, 0.3f, 0 } },
        { { -1, 1, 0 }, { -0.3f, 1, 0.5f }, { 0.3f, 1, -0.5f }, { 1, 1, 0 } },
    };
    static const GLfloat red[4] = { 1, 0.2f, 0.2f, 1 }, blue[4] = { 0.2f, 0.3f, 1, 1 };
    int i, k;
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 9; i++) {
        glShadeModel(i % 2 ? GL_FLAT : GL_SMOOTH);
        panel(modes[i], i % 4, i / 4, 3.0f + i);
    }
    glShadeModel(GL_SMOOTH);
    disc(1, 2);
    /* The same disc outlined: its closing edge comes in the last part. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glShadeModel(GL_FLAT);
    disc(2, 2);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* An array draw of LONG elements. */
    for (k = 0; k < LONG; k++)
        spiral(k, LONG, 0, 3, 9.0f, array[k]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, array);
    glColor3f(1, 0.8f, 0.2f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, LONG);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* Lit, with the material changing inside one long fan. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.25f, 0.75f);
    for (k = 0; k <= LONG; k++) {
        float a = 6.2831853f * k / LONG;
        if (k % 3000 == 0)
            glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (k / 3000) % 2 ? red : blue);
        glVertex2f(0.25f + 0.2f * cosf(a), 0.75f + 0.2f * sinf(a));
    }
    glEnd();
    glDisable(GL_LIGHTING);
    /* An evaluator mesh of 150 x 150 points, drawn as points: one primitive of 22801. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(150, 0, 1, 150, 0, 1);
    glPushMatrix();
    glTranslatef(0.75f, 0.75f, 0);
    glScalef(0.2f, 0.2f, 0.2f);
    glColor3f(0.3f, 1, 0.5f);
    glEvalMesh2(GL_POINT, 0, 150, 0, 150);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(SIZE, SIZE);
    glutCreateWindow("hostile_long_primitives");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
