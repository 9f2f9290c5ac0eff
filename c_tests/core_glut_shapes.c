/* core_glut_shapes: every GLUT geometric object, solid (the first nine cells)
 * and wire (the next nine), unlit, one flat glColor per shape, in a
 * 6x3 grid of viewports each with its own gluPerspective, depth tested:
 * exact silhouettes and line placement of each mesh. */
#include <GL/glut.h>

#define CELL 80

static void place(int index)
{
    glViewport((index % 6) * CELL, (2 - index / 6) * CELL, CELL, CELL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(25.0, 1.0, 0.0, 0.0);
    glRotatef(-35.0, 0.0, 1.0, 0.0);
}

static void shape(int which, int solid)
{
    switch (which) {
    case 0: if (solid) glutSolidSphere(0.9, 16, 12); else glutWireSphere(0.9, 16, 12); break;
    case 1: if (solid) glutSolidCube(1.2); else glutWireCube(1.2); break;
    case 2:
        glTranslatef(0.0, 0.0, -0.6);
        if (solid) glutSolidCone(0.7, 1.4, 16, 6); else glutWireCone(0.7, 1.4, 16, 6);
        break;
    case 3: if (solid) glutSolidTorus(0.25, 0.65, 12, 24); else glutWireTorus(0.25, 0.65, 12, 24); break;
    case 4: if (solid) glutSolidTeapot(0.7); else glutWireTeapot(0.7); break;
    case 5: if (solid) glutSolidIcosahedron(); else glutWireIcosahedron(); break;
    case 6: if (solid) glutSolidOctahedron(); else glutWireOctahedron(); break;
    case 7: if (solid) glutSolidTetrahedron(); else glutWireTetrahedron(); break;
    default:
        glScalef(0.55, 0.55, 0.55);
        if (solid) glutSolidDodecahedron(); else glutWireDodecahedron();
        break;
    }
}

static void display(void)
{
    static const GLfloat colors[9][3] = {
        { 1.0, 0.3, 0.3 }, { 0.3, 1.0, 0.3 }, { 0.3, 0.5, 1.0 },
        { 1.0, 1.0, 0.3 }, { 1.0, 0.5, 0.0 }, { 0.3, 1.0, 1.0 },
        { 1.0, 0.3, 1.0 }, { 0.9, 0.9, 0.9 }, { 0.6, 0.4, 1.0 } };
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 18; i++) {
        int which = i % 9, solid = i < 9;
        place(i);
        glColor3fv(colors[which]);
        shape(which, solid);
    }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(6 * CELL, 3 * CELL);
    glutCreateWindow("glut shapes");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
