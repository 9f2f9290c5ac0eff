/* poly_mode: glPolygonMode per face. A lit torus in GL_LINE and a lit sphere
 * with front faces as lines and back faces as points (no culling), a cube with
 * GL_FRONT GL_FILL and GL_BACK GL_LINE, then 2D outlines: a GL_POLYGON, GL_QUADS
 * and GL_TRIANGLES with glEdgeFlag(GL_FALSE) on some edges (those edges must
 * vanish), a quad strip and a triangle fan (interior edges drawn), points mode
 * on quads with edge flags, and culling still by facing before the mode. */
#include <GL/glut.h>

static void lit_objects(void)
{
    GLfloat pos[] = {2.0f, 3.0f, 4.0f, 0.0f};
    GLfloat red[] = {0.9f, 0.3f, 0.2f, 1.0f};
    GLfloat blue[] = {0.3f, 0.5f, 0.9f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_DEPTH_TEST);

    glPushMatrix();
    glTranslatef(-1.093f, 0.917f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glutSolidTorus(0.18, 0.45, 10, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.013f, 0.917f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(2.0f);
    glutSolidSphere(0.5, 12, 8);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.107f, 0.917f, 0.0f);
    glRotatef(33.0f, 1.0f, 0.8f, 0.1f);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT); /* only back faces remain, drawn as lines */
    glutSolidCube(0.6);
    glDisable(GL_CULL_FACE);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glPointSize(1.0f);
}

static void outlines(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    /* A pentagon with its third edge hidden. */
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POLYGON);
    glVertex2f(-1.5f, -0.5f);
    glVertex2f(-1.0f, -0.45f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(-0.9f, -0.1f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-1.25f, 0.1f);
    glVertex2f(-1.55f, -0.15f);
    glEnd();

    /* Two quads, smooth colours, one edge off in the second. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.7f, -0.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(-0.3f, -0.5f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.35f, -0.1f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.75f, -0.15f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex2f(-0.2f, -0.5f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.2f, -0.45f);
    glEdgeFlag(GL_TRUE);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(0.15f, -0.1f);
    glVertex2f(-0.25f, -0.05f);
    glEnd();

    /* Triangles: the second has its first edge off. */
    glColor3f(0.8f, 0.4f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.35f, -0.5f); glVertex2f(0.75f, -0.5f); glVertex2f(0.55f, -0.1f);
    glEdgeFlagv((const GLboolean[]){GL_FALSE});
    glVertex2f(0.85f, -0.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(1.25f, -0.45f); glVertex2f(1.05f, -0.1f);
    glEnd();

    /* Quad strip and fan: interior edges are drawn. */
    glBegin(GL_QUAD_STRIP);
    glColor3f(0.2f, 1.0f, 0.4f);
    glVertex2f(-1.5f, -1.3f); glVertex2f(-1.5f, -0.8f);
    glColor3f(1.0f, 0.2f, 0.4f);
    glVertex2f(-1.1f, -1.25f); glVertex2f(-1.1f, -0.75f);
    glColor3f(0.2f, 0.4f, 1.0f);
    glVertex2f(-0.7f, -1.3f); glVertex2f(-0.7f, -0.85f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.2f, -1.05f);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(0.1f, -1.05f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(0.0f, -0.8f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.35f, -0.8f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(-0.5f, -1.1f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(-0.25f, -1.35f);
    glEnd();

    /* Points mode: only vertices whose edge flag is on. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(0.3f, -1.3f); glVertex2f(0.7f, -1.3f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.7f, -0.9f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(0.3f, -0.9f);
    glEnd();

    /* Flat shaded back-facing (clockwise) polygon in line mode, culling off; then
     * the same one culled as a back face. */
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    glColor3f(0.0f, 1.0f, 0.5f); glVertex2f(0.9f, -0.9f);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(0.9f, -1.3f);
    glVertex2f(1.3f, -1.3f);
    glVertex2f(1.4f, -0.95f);
    glEnd();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glBegin(GL_POLYGON);
    glVertex2f(1.0f, -1.0f); glVertex2f(1.0f, -1.2f); glVertex2f(1.2f, -1.2f);
    glEnd();
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

static void display(void)
{
    GLint modes[2];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.6, 1.6, -1.6, 1.6, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lit_objects();
    outlines();
    /* The state reads back; a wrong one would paint a red bar. */
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glGetIntegerv(GL_POLYGON_MODE, modes);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (modes[0] != GL_LINE || modes[1] != GL_POINT) {
        glColor3f(1.0f, 0.0f, 0.0f);
        glRectf(-1.6f, 1.5f, 1.6f, 1.6f);
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("polygon mode");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
