/* lit_directional_vs_positional: the lecture's question "what if I set the
 * position to (0,0,1,0)?". Left: light 0 at (1,1.5,1,0), a directional
 * light (every vertex sees the same direction). Right: (1,1.5,1,1), a
 * positional light at that point, close to the scene, so the floor gets a
 * bright spot and the spheres are lit from different angles. Same scene,
 * same materials. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 20; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 20; j++) {
            glVertex3f(-2.0 + j * 0.2, -1.0, -2.0 + i * 0.2);
            glVertex3f(-2.0 + j * 0.2, -1.0, -2.0 + (i + 1) * 0.2);
        }
        glEnd();
    }
}

static void scene(void)
{
    static const GLfloat grey[] = { 0.7, 0.7, 0.7, 1.0 };
    static const GLfloat orange[] = { 1.0, 0.6, 0.2, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat shininess[] = { 20.0 };

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    floor_grid();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glPushMatrix();
    glTranslatef(-0.8, -0.4, 0.0);
    glutSolidSphere(0.6, 32, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9, -0.5, -0.8);
    glutSolidSphere(0.5, 32, 24);
    glPopMatrix();
}

static void view(int x, GLfloat w)
{
    GLfloat position[] = { 1.0, 1.5, 1.0, 0.0 };
    position[3] = w;

    glViewport(x, 0, 200, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 4.0, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);   /* fixed in the world */
    scene();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    view(0, 0.0);
    view(200, 1.0);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 200);
    glutCreateWindow("directional vs positional");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
