/* lit_lecture: exactly the light and material of the shading lecture
 * (CS 543 lecture 9, "Setting Light Property" / "Setting Material Example"):
 * light 0 ambient (0,0,0,1), diffuse and specular (1,1,1,1), position
 * (0,0,1,1); material ambient-and-diffuse (1,0.5,0.8,1) on both faces,
 * specular (1,1,1,1) and shininess 5 on the front. The light is set in init
 * under an identity modelview, as lecture code does, so it sits at eye
 * coordinates (0,0,1). Smooth shaded spheres at several depths under
 * gluPerspective + gluLookAt. */
#include <GL/glut.h>

static void init(void)
{
    GLfloat light_ambient[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat light_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_position[] = {0.0, 0.0, 1.0, 1.0};
    GLfloat mat_amb_diff[] = {1.0, 0.5, 0.8, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat shininess[] = {5.0};

    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat_amb_diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0, 0.0, 0.0, 0.0);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glutSolidSphere(1.0, 40, 30);            /* the lecture's sphere */

    glPushMatrix();
    glTranslatef(-2.2, -0.6, -1.5);
    glutSolidSphere(0.7, 24, 18);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.0, 0.8, -3.0);
    glutSolidSphere(0.9, 12, 8);             /* coarse: Gouraud facets show */
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.1, -1.1, 1.5);
    glutSolidSphere(0.4, 20, 16);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("lecture shading");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
