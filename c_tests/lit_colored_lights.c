/* lit_colored_lights: three coloured positional lights (red, green, blue)
 * and a dim yellow directional one, each with its own specular colour, on a
 * white sphere and torus and a grey tessellated floor. The lecture's
 * per-channel equations (Illum_r, Illum_g, Illum_b) make the overlaps mix
 * additively and clamp where they exceed 1. */
#include <GL/glut.h>

static void floor_grid(void)
{
    int i, j;
    glNormal3f(0.0, 1.0, 0.0);
    for (i = 0; i < 24; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 24; j++) {
            glVertex3f(-3.0 + j * 0.25, -1.0, -3.0 + i * 0.25);
            glVertex3f(-3.0 + j * 0.25, -1.0, -3.0 + (i + 1) * 0.25);
        }
        glEnd();
    }
}

static void light(GLenum id, GLfloat r, GLfloat g, GLfloat b,
                  GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    GLfloat color[4], specular[4], position[4];
    color[0] = r; color[1] = g; color[2] = b; color[3] = 1.0;
    specular[0] = 0.5 + 0.5 * r; specular[1] = 0.5 + 0.5 * g;
    specular[2] = 0.5 + 0.5 * b; specular[3] = 1.0;
    position[0] = x; position[1] = y; position[2] = z; position[3] = w;
    glLightfv(id, GL_DIFFUSE, color);
    glLightfv(id, GL_SPECULAR, specular);
    glLightfv(id, GL_POSITION, position);
    glEnable(id);
}

static void display(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    static const GLfloat grey[] = { 0.45, 0.45, 0.45, 1.0 };
    static const GLfloat shininess[] = { 40.0 };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);

    light(GL_LIGHT0, 1.0, 0.0, 0.0, -2.0, 1.0, 1.0, 1.0);
    light(GL_LIGHT1, 0.0, 1.0, 0.0, 2.0, 1.0, 1.0, 1.0);
    light(GL_LIGHT2, 0.0, 0.0, 1.0, 0.0, 2.0, -1.5, 1.0);
    light(GL_LIGHT3, 0.3, 0.3, 0.0, 0.0, 1.0, 1.0, 0.0);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    floor_grid();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);

    glPushMatrix();
    glTranslatef(-0.7, -0.1, 0.0);
    glutSolidSphere(0.8, 40, 30);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2, -0.5, 0.5);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glutSolidTorus(0.2, 0.5, 16, 32);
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
    glutCreateWindow("coloured lights");
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
