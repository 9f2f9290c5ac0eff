/* Shared by the lit_color_material_*.c programs, which differ only in the material glColor
 * tracks and the material they keep fixed. Each defines, before including this file:
 *   TRACKED_MATERIAL  the glColorMaterial mode (GL_AMBIENT, GL_DIFFUSE, ...),
 *   WINDOW_TITLE      its window title,
 *   fixed_material()  the glMaterial calls of the untracked reflectances (run first in init).
 * The scene: the first sphere uses the colour given BEFORE glEnable(GL_COLOR_MATERIAL), which
 * takes effect when it is enabled; the next three each get their own glColor; the floor has a
 * glColor per vertex inside glBegin/glEnd (per-vertex material, smooth shaded); the last sphere
 * is drawn after glDisable(GL_COLOR_MATERIAL) and a white glColor, which must be ignored: it
 * keeps the floor's last colour. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 12; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 20; j++) {
            glColor3f(j / 20.0, 0.2 + i / 15.0, 1.0 - j / 20.0);
            glVertex3f(-3.0 + j * 0.3, -1.0, -1.8 + i * 0.3);
            glColor3f(j / 20.0, 0.2 + (i + 1) / 15.0, 1.0 - j / 20.0);
            glVertex3f(-3.0 + j * 0.3, -1.0, -1.8 + (i + 1) * 0.3);
        }
        glEnd();
    }
}

static void sphere_at(float x)
{
    glPushMatrix();
    glTranslatef(x, -0.4, 0.0);
    glutSolidSphere(0.5, 32, 24);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 4.5, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);

    glColorMaterial(GL_FRONT, TRACKED_MATERIAL);
    glColor3f(1.0, 0.2, 0.2);
    glEnable(GL_COLOR_MATERIAL);
    sphere_at(-2.4);
    glColor3f(0.2, 1.0, 0.2);
    sphere_at(-1.2);
    glColor3f(0.2, 0.3, 1.0);
    sphere_at(0.0);
    glColor4f(1.0, 0.8, 0.0, 1.0);
    sphere_at(1.2);
    floor_grid();
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1.0, 1.0, 1.0);
    sphere_at(2.4);

    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat light_position[] = { 1.0, 3.0, 3.0, 1.0 };
    static const GLfloat light_ambient[] = { 0.2, 0.2, 0.2, 1.0 };
    static const GLfloat global_ambient[] = { 0.3, 0.3, 0.3, 1.0 };

    fixed_material();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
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
    glutInitWindowSize(320, 200);
    glutCreateWindow(WINDOW_TITLE);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
