/* lit_glut_shapes: every GLUT geometric object, solid (the first nine cells)
 * and wire (the next nine), lit by one white positional light and one dim
 * blue directional light, smooth shaded, with a specular highlight and a
 * different diffuse material per shape. Checks the normals GLUT generates
 * for each mesh (faceted for the polyhedra, smooth for sphere/torus/teapot),
 * and the teapot's clockwise front faces. */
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

static void init_lights(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat blue[] = { 0.2, 0.2, 0.6, 1.0 };
    static const GLfloat key_position[] = { 2.0, 3.0, 4.0, 1.0 };
    static const GLfloat fill_direction[] = { -1.0, -0.5, 0.3, 0.0 };
    static const GLfloat shininess[] = { 30.0 };

    /* set with an identity modelview: the lights are fixed to the eye */
    glLightfv(GL_LIGHT0, GL_POSITION, key_position);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_direction);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);      /* the dodecahedron is drawn scaled */
    glShadeModel(GL_SMOOTH);
}

static void display(void)
{
    static const GLfloat colors[9][4] = {
        { 1.0, 0.3, 0.3, 1.0 }, { 0.3, 1.0, 0.3, 1.0 }, { 0.3, 0.5, 1.0, 1.0 },
        { 1.0, 1.0, 0.3, 1.0 }, { 1.0, 0.5, 0.0, 1.0 }, { 0.3, 1.0, 1.0, 1.0 },
        { 1.0, 0.3, 1.0, 1.0 }, { 0.9, 0.9, 0.9, 1.0 }, { 0.6, 0.4, 1.0, 1.0 } };
    int i;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 18; i++) {
        int which = i % 9, solid = i < 9;
        place(i);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[which]);
        shape(which, solid);
    }
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(6 * CELL, 3 * CELL);
    glutCreateWindow("lit glut shapes");
    glEnable(GL_DEPTH_TEST);
    init_lights();
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
