/* lit_material_in_begin_end: glMaterialfv called between glBegin and glEnd
 * (allowed by the spec) changes the material per vertex. A lit, smooth wavy
 * quad-strip sheet whose diffuse colour changes at every column, a
 * triangle fan whose centre and rim have different emission and shininess,
 * and a strip where glMaterial is set only every other vertex (the value
 * must persist to the following vertices). */
#include <GL/glut.h>
#include <math.h>

static void sheet(void)
{
    int i, j;
    for (i = 0; i < 8; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            GLfloat color[4];
            float x = -2.0 + j * 0.25;
            float y0 = -0.2 + i * 0.2, y1 = y0 + 0.2;
            color[0] = j / 16.0; color[1] = 0.3 + 0.5 * (i % 2); color[2] = 1.0 - j / 16.0; color[3] = 1.0;
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
            glNormal3f(-0.6 * cos(x * 2.0), 0.0, 1.0);
            glVertex3f(x, y1, 0.3 * sin(x * 2.0));
            glVertex3f(x, y0, 0.3 * sin(x * 2.0));
        }
        glEnd();
    }
}

static void medallion(void)
{
    static const GLfloat glow[] = { 0.5, 0.4, 0.0, 1.0 };
    static const GLfloat none[] = { 0.0, 0.0, 0.0, 1.0 };
    static const GLfloat rim_color[] = { 0.6, 0.1, 0.6, 1.0 };
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glMaterialfv(GL_FRONT, GL_EMISSION, glow);
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex3f(0.0, 0.0, 0.3);
    glMaterialfv(GL_FRONT, GL_EMISSION, none);
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, rim_color);
    for (i = 0; i <= 16; i++) {
        float a = 2.0 * M_PI * i / 16.0;
        glNormal3f(cos(a), sin(a), 0.8);
        glVertex3f(0.7 * cos(a), 0.7 * sin(a), 0.0);
    }
    glEnd();
}

static void sparse_strip(void)
{
    static const GLfloat red[] = { 1.0, 0.1, 0.1, 1.0 };
    static const GLfloat cyan[] = { 0.1, 0.9, 0.9, 1.0 };
    int i;
    glNormal3f(0.6, -0.4, 1.0);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 10; i++) {
        if (i % 4 == 0)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
        else if (i % 4 == 2)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, cyan);
        glVertex3f(-2.0 + i * 0.4, (i % 2) ? -1.6 : -1.1, 0.0);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glScalef(0.6, 1.0, 1.0);
    glTranslatef(-0.7, 0.0, 0.0);
    sparse_strip();
    glPopMatrix();
    sheet();
    glPushMatrix();
    glTranslatef(1.3, -0.9, 0.2);
    medallion();
    glPopMatrix();

    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { -1.0, 1.0, 3.0, 0.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0);
    glEnable(GL_NORMALIZE);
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
    glutInitWindowSize(320, 240);
    glutCreateWindow("material in begin/end");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
