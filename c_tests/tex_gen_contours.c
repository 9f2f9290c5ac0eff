/* tex_gen_contours: the texture-mapping lecture's contour program. A 1D stripe texture (a red
 * band, then green) is wrapped around lit teapots by generated s coordinates: top left,
 * GL_OBJECT_LINEAR on the plane x = 0 (the stripes stay on the teapot as it turns); top right,
 * GL_OBJECT_LINEAR on a slanted plane; bottom left, GL_EYE_LINEAR on the same slanted plane given
 * under the identity modelview (the stripes stay in the window as the teapot turns); bottom
 * right, GL_EYE_LINEAR set from a display list while the modelview holds a rotation, then a 2D
 * checkerboard on a quad with s, t and q generated (q linear in y: a projective warp), inside
 * glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT) so that the teapot drawn after the pop has the
 * state of before. */
#include <GL/glut.h>

#define STRIPES 32
static GLubyte stripes[STRIPES][4];
static GLubyte checker[16][16][3];
static GLuint names[2];
static GLuint eye_plane_list;

static const GLfloat x_equals_zero[] = { 1.0f, 0.0f, 0.0f, 0.0f };
static const GLfloat slanted[] = { 1.0f, 1.0f, 1.0f, 0.0f };

static void make_images(void)
{
    int i, j;
    for (i = 0; i < STRIPES; i++) {
        stripes[i][0] = (GLubyte)(i <= 4 ? 255 : 0);
        stripes[i][1] = (GLubyte)(i > 4 ? 255 : 0);
        stripes[i][2] = (GLubyte)(i * 6);
        stripes[i][3] = 255;
    }
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            int on = ((i / 4) + (j / 4)) % 2;
            checker[i][j][0] = (GLubyte)(on ? 250 : 30);
            checker[i][j][1] = (GLubyte)(on ? 220 : 60);
            checker[i][j][2] = (GLubyte)(on ? 90 : 200);
        }
}

static void init(void)
{
    static const GLfloat planes_in_list[] = { 0.5f, 0.0f, 0.5f, 0.25f };
    make_images();
    glClearColor(0.05f, 0.05f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, STRIPES, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    eye_plane_list = glGenLists(1);
    glNewList(eye_plane_list, GL_COMPILE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, planes_in_list);
    glEndList();

    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
}

static void viewport(int column, int row)
{
    int w = glutGet(GLUT_WINDOW_WIDTH) / 2, h = glutGet(GLUT_WINDOW_HEIGHT) / 2;
    glViewport(column * w, row * h, w, h);
}

static void teapot(float turn)
{
    glPushMatrix();
    glRotatef(turn, 0.0f, 0.0f, 1.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTeapot(1.6);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_S);

    viewport(0, 1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, x_equals_zero);
    teapot(45.0f);

    viewport(1, 1);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, slanted);
    teapot(-30.0f);

    viewport(0, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glPushMatrix();
    glLoadIdentity();
    glTexGenfv(GL_S, GL_EYE_PLANE, slanted);
    glPopMatrix();
    teapot(60.0f);

    viewport(1, 0);
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
    glPushMatrix();
    glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
    glCallList(eye_plane_list);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.0f, 0.9f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    teapot(10.0f);
    glPopMatrix();
    {
        static const GLfloat s_plane[] = { 0.5f, 0.0f, 0.0f, 0.5f };
        static const GLfloat t_plane[] = { 0.0f, 0.5f, 0.0f, 0.5f };
        static const GLfloat q_plane[] = { 0.0f, 0.35f, 0.0f, 1.0f };
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_1D);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, names[1]);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
        glTexGenfv(GL_Q, GL_OBJECT_PLANE, q_plane);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_Q);
        glColor3f(1.0f, 1.0f, 1.0f);
        glBegin(GL_QUADS);
        glVertex2f(-0.2f, -2.6f);
        glVertex2f(-0.2f, 0.2f);
        glVertex2f(2.6f, 0.2f);
        glVertex2f(2.6f, -2.6f);
        glEnd();
    }
    glPopAttrib();
    /* The state of before the push: lit, 1D, s eye-linear on the slanted plane, no t or q. */
    glPushMatrix();
    glTranslatef(-1.2f, -1.4f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    teapot(0.0f);
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -3.0 * h / w, 3.0 * h / w, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("tex_gen_contours");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
