/* lecture_shading: the scene of the shading lecture (CS 543, lecture 9).
 *
 * One light and one material, with exactly the lecture's values:
 *   light 0: ambient (0,0,0,1), diffuse (1,1,1,1), specular (1,1,1,1),
 *            position (0,0,1,1)  -- try (0,0,1,0) for a directional light
 *   material: ambient and diffuse (1,0.5,0.8,1) on both faces,
 *             specular (1,1,1,1) and shininess 5 on the front
 * lighting a smooth (Gouraud) shaded sphere. Keys: 'f' flat, 's' smooth,
 * 'd' toggles the light between positional and directional, 'q' quits.
 *
 * Build: glint cc lecture_shading.c -o lecture_shading
 *    or: gcc lecture_shading.c -o lecture_shading -lglut -lGLU -lGL -lm */
#include <stdlib.h>
#include <GL/glut.h>

static GLfloat light_position[] = {0.0, 0.0, 1.0, 1.0};

static void init(void)
{
    GLfloat light_ambient[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat light_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat mat_amb_diff[] = {1.0, 0.5, 0.8, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat shininess[] = {5.0};

    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);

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
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glutSolidSphere(1.0, 32, 24);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLfloat)w / (GLfloat)(h ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    switch (key) {
    case 'f': glShadeModel(GL_FLAT); break;
    case 's': glShadeModel(GL_SMOOTH); break;
    case 'd':
        /* the light is re-specified under the identity, as in init */
        light_position[3] = (light_position[3] == 0.0) ? 1.0 : 0.0;
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, light_position);
        break;
    case 'q': case 27: exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(500, 500);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("Lecture 9: shading");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
