/* poly_offset: the classic hidden-line look. A lit solid torus and teapot are
 * drawn filled with glPolygonOffset(1, 1) on GL_POLYGON_OFFSET_FILL, then their
 * wireframe in GL_LINE on top with the depth test: the lines win over their own
 * faces. Two more tori push the lines back instead (GL_POLYGON_OFFSET_LINE
 * with positive offset) so the fill hides them, and a row of squares at equal
 * depth shows units alone deciding which of two coplanar quads wins. */
#include <GL/glut.h>

static void solid_then_wire(void (*shape)(void), int offset_lines)
{
    GLfloat grey[] = {0.6f, 0.6f, 0.65f, 1.0f};
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
    if (!offset_lines)
        glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    shape();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.2f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (offset_lines) {
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(1.0f, 8.0f);
    }
    shape();
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void torus(void) { glutSolidTorus(0.15, 0.4, 8, 14); }
static void teapot(void) { glutSolidTeapot(0.4); }

static void coplanar_squares(void)
{
    int i;
    glDisable(GL_LIGHTING);
    for (i = 0; i < 4; i++) {
        float x = -1.45f + i * 0.75f;
        glColor3f(0.2f, 0.4f, 1.0f);
        glRectf(x, -1.45f, x + 0.6f, -0.95f);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, (float)(i - 2)); /* -2, -1 pull forward; 0, 1 do not */
        glColor3f(1.0f, 0.3f, 0.2f);
        glRectf(x + 0.1f, -1.4f, x + 0.5f, -1.0f);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
}

static void display(void)
{
    GLfloat pos[] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLfloat v[2];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    glPushMatrix();
    glTranslatef(-0.73f, 0.77f, 0.0f);
    glRotatef(50.0f, 1.0f, 0.2f, 0.0f);
    solid_then_wire(torus, 0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.77f, 0.73f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.3f, 0.0f);
    solid_then_wire(teapot, 0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.73f, -0.27f, 0.0f);
    glRotatef(50.0f, 1.0f, 0.2f, 0.0f);
    solid_then_wire(torus, 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.77f, -0.31f, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.6f, 0.0f);
    solid_then_wire(torus, 1);
    glPopMatrix();

    glDepthFunc(GL_LESS);
    coplanar_squares();

    /* The state reads back; a wrong value paints a red bar. */
    glPolygonOffset(1.5f, 4.0f);
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, v);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, v + 1);
    if (v[0] != 1.5f || v[1] != 4.0f) {
        glDisable(GL_DEPTH_TEST);
        glColor3f(1.0f, 0.0f, 0.0f);
        glRectf(-1.5f, 1.4f, 1.5f, 1.5f);
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("polygon offset");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
