/* list_basic: a lit object compiled once with GL_COMPILE (material, normals, quads of a
 * faceted box and a triangle fan roof) and drawn five times under different modelview
 * matrices and light-model ambients set outside the list. The list is compiled in the first
 * display call, after glClear and the view are set, so a compile that drew would leave a house
 * at the origin. */
#include <GL/glut.h>

static GLuint house;

static void face(float nx, float ny, float nz, const float v[4][3])
{
    int i;
    glNormal3f(nx, ny, nz);
    for (i = 0; i < 4; i++)
        glVertex3fv(v[i]);
}

static void build_house(void)
{
    static const float front[4][3] = { { -0.5, -0.5, 0.5 }, { 0.5, -0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { -0.5, 0.5, 0.5 } };
    static const float right[4][3] = { { 0.5, -0.5, 0.5 }, { 0.5, -0.5, -0.5 }, { 0.5, 0.5, -0.5 }, { 0.5, 0.5, 0.5 } };
    static const float left[4][3] = { { -0.5, -0.5, -0.5 }, { -0.5, -0.5, 0.5 }, { -0.5, 0.5, 0.5 }, { -0.5, 0.5, -0.5 } };
    static const float back[4][3] = { { 0.5, -0.5, -0.5 }, { -0.5, -0.5, -0.5 }, { -0.5, 0.5, -0.5 }, { 0.5, 0.5, -0.5 } };
    static const GLfloat wall[] = { 0.8, 0.7, 0.5, 1.0 };
    static const GLfloat roof[] = { 0.7, 0.2, 0.1, 1.0 };

    house = glGenLists(1);
    glNewList(house, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, wall);
    glBegin(GL_QUADS);
    face(0, 0, 1, front);
    face(1, 0, 0, right);
    face(-1, 0, 0, left);
    face(0, 0, -1, back);
    glEnd();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, roof);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.7071, 0.7071);
    glVertex3f(-0.5, 0.5, 0.5); glVertex3f(0.5, 0.5, 0.5); glVertex3f(0.0, 1.0, 0.0);
    glNormal3f(0.7071, 0.7071, 0.0);
    glVertex3f(0.5, 0.5, 0.5); glVertex3f(0.5, 0.5, -0.5); glVertex3f(0.0, 1.0, 0.0);
    glNormal3f(-0.7071, 0.7071, 0.0);
    glVertex3f(-0.5, 0.5, -0.5); glVertex3f(-0.5, 0.5, 0.5); glVertex3f(0.0, 1.0, 0.0);
    glEnd();
    glEndList();
}

static void display(void)
{
    static const float places[5][4] = {
        { -2.2, -1.0, 0.0, 20.0 }, { 0.0, -1.2, -1.0, 45.0 }, { 2.2, -1.0, 0.0, -30.0 },
        { -1.1, 1.2, -2.0, 70.0 }, { 1.3, 1.0, -0.5, -60.0 },
    };
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    if (!house)
        build_house();
    for (i = 0; i < 5; i++) {
        GLfloat ambient[4] = { 0.1f * i, 0.1f, 0.3f - 0.05f * i, 1.0f };
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
        glPushMatrix();
        glTranslatef(places[i][0], places[i][1], places[i][2]);
        glRotatef(places[i][3], 0.0, 1.0, 0.0);
        glScalef(1.0 + 0.2 * i, 1.0, 1.0);
        glCallList(house);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void init(void)
{
    static const GLfloat position[] = { 2.0, 4.0, 5.0, 0.0 };
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.2, 0.2, 0.25, 1.0);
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
    glutCreateWindow("list basic");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
