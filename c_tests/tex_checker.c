/* tex_checker: the texture-mapping lecture's first program. A 64x64 checkerboard made in
 * code, bound to a texture object, GL_NEAREST, GL_REPEAT and GL_DECAL, mapped on a square
 * facing the eye and on one slanted away in perspective; a third quad repeats it 3x2 times with
 * GL_MODULATE under a colour per vertex, and a fourth is a 1D texture ramp with GL_REPLACE. */
#include <GL/glut.h>

#define SIZE 64
static GLubyte checker[SIZE][SIZE][4];
static GLubyte ramp[16][3];
static GLuint names[2];

static void make_images(void)
{
    int i, j;
    for (i = 0; i < SIZE; i++) {
        for (j = 0; j < SIZE; j++) {
            int c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
            checker[i][j][0] = (GLubyte)c;
            checker[i][j][1] = (GLubyte)(c ? 255 : 40);
            checker[i][j][2] = (GLubyte)(c ? 60 : 200);
            checker[i][j][3] = 255;
        }
    }
    for (i = 0; i < 16; i++) {
        ramp[i][0] = (GLubyte)(i * 16);
        ramp[i][1] = (GLubyte)(255 - i * 16);
        ramp[i][2] = (GLubyte)((i % 4) * 80);
    }
}

static void init(void)
{
    make_images();
    glClearColor(0.1, 0.1, 0.15, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0);
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0);
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0);
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0);

    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0);
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0);
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421);
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421);
    glEnd();

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.3, 0.3); glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -2.6, 0.0);
    glColor3f(0.3, 1.0, 0.3); glTexCoord2f(3.0, 0.0); glVertex3f(0.0, -2.6, 0.0);
    glColor3f(0.3, 0.3, 1.0); glTexCoord2f(3.0, 2.0); glVertex3f(0.0, -1.4, 0.0);
    glColor3f(1.0, 1.0, 1.0); glTexCoord2f(0.0, 2.0); glVertex3f(-2.0, -1.4, 0.0);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord1f(-0.25); glVertex3f(0.5, -2.6, 0.0);
    glTexCoord1f(1.25); glVertex3f(2.5, -2.6, 0.0);
    glTexCoord1f(1.25); glVertex3f(2.5, -1.4, 0.0);
    glTexCoord1f(-0.25); glVertex3f(0.5, -1.4, 0.0);
    glEnd();
    glDisable(GL_TEXTURE_1D);

    /* Untextured after texturing: the plain colour again. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.8, 0.0);
    glVertex3f(-0.4, 1.3, 0.0); glVertex3f(0.4, 1.3, 0.0); glVertex3f(0.0, 1.9, 0.0);
    glEnd();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.3, -4.2);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("tex_checker");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
