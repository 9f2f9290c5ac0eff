/* flat_vs_smooth: the lecture's "Flat shading / Smooth shading" comparison.
 * The same lit sphere and torus twice: on the left with glShadeModel(GL_FLAT)
 * (one colour per polygon, from its provoking vertex: Mach bands show at the
 * edges), on the right with glShadeModel(GL_SMOOTH) (Gouraud: the vertex
 * colours are interpolated).
 *
 * Build: glint cc flat_vs_smooth.c -o flat_vs_smooth */
#include <stdlib.h>
#include <GL/glut.h>

static int width = 640, height = 320;

static void draw_objects(void)
{
    glPushMatrix();
    glTranslatef(0.0, 0.4, 0.0);
    glRotatef(-90.0, 1.0, 0.0, 0.0);      /* poles up and down */
    glutSolidSphere(1.0, 16, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0, -1.1, 0.5);
    glRotatef(70.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.2, 0.7, 10, 20);
    glPopMatrix();
}

static void half(int x, GLenum model)
{
    glViewport(x, 0, width / 2, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLfloat)(width / 2) / (GLfloat)height, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 6.0, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
    glShadeModel(model);
    draw_objects();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    half(0, GL_FLAT);
    half(width / 2, GL_SMOOTH);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    width = w;
    height = h ? h : 1;
}

static void keyboard(unsigned char key, int x, int y)
{
    if (key == 'q' || key == 27)
        exit(0);
}

static void init(void)
{
    GLfloat light_position[] = {2.0, 3.0, 4.0, 0.0};
    GLfloat mat_amb_diff[] = {0.3, 0.6, 1.0, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat shininess[] = {30.0};

    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_amb_diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(width, height);
    glutCreateWindow("flat vs smooth");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
