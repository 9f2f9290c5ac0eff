/* spinning_teapot: the classic idle-callback animation. glutIdleFunc turns
 * the teapot a fixed step per frame and asks for a redisplay; the frame is
 * drawn into the back buffer and shown with glutSwapBuffers. The angle
 * depends only on the frame count, so under `glint run --frames N` the N-th
 * frame is always the same picture.
 *
 * Build: glint cc spinning_teapot.c -o spinning_teapot */
#include <stdlib.h>
#include <GL/glut.h>

static float angle = 0.0;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(angle, 0.0, 1.0, 0.0);
    glutSolidTeapot(1.0);
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 3.0;
    if (angle >= 360.0)
        angle -= 360.0;
    glutPostRedisplay();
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
    if (key == 'q' || key == 27)
        exit(0);
}

static void init(void)
{
    GLfloat light_position[] = {2.0, 4.0, 3.0, 1.0};
    GLfloat mat_amb_diff[] = {0.9, 0.6, 0.2, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat shininess[] = {50.0};

    glClearColor(0.1, 0.1, 0.2, 1.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_amb_diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("spinning teapot");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
