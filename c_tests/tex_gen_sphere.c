/* tex_gen_sphere: environment mapping. A 64x64 "sky and floor" image made in code (a blue
 * gradient above, a checkerboard below, a bright sun) is the environment. Top left: a GLUT
 * sphere with GL_SPHERE_MAP s and t, GL_REPLACE. Top right: a lit teapot, sphere-mapped with
 * GL_MODULATE, under a uniform scale with GL_NORMALIZE (left) and GL_RESCALE_NORMAL (right).
 * Bottom left: GL_REFLECTION_MAP s, t and r on a torus in perspective, the texture matrix
 * taking [-1, 1] to [0, 1]. Bottom right: GL_NORMAL_MAP on a turned sphere, the same texture
 * matrix, and a sphere-mapped cube compiled into a display list with its glTexGen calls. */
#include <GL/glut.h>

#define SIZE 64
static GLubyte sky[SIZE][SIZE][3];
static GLuint cube_list;

static void make_image(void)
{
    int i, j;
    for (i = 0; i < SIZE; i++)
        for (j = 0; j < SIZE; j++) {
            GLubyte *p = sky[i][j];
            float dx = j - 40.0f, dy = i - 46.0f;
            if (dx * dx + dy * dy < 40.0f) {
                p[0] = 255; p[1] = 240; p[2] = 180;
            } else if (i >= SIZE / 2) {
                p[0] = (GLubyte)(40 + (i - 32) * 2);
                p[1] = (GLubyte)(90 + (i - 32) * 3);
                p[2] = (GLubyte)(160 + (i - 32) * 2);
            } else {
                int on = ((i / 8) + (j / 8)) % 2;
                p[0] = (GLubyte)(on ? 200 : 70);
                p[1] = (GLubyte)(on ? 160 : 50);
                p[2] = (GLubyte)(on ? 90 : 40);
            }
        }
}

static void sphere_map(void)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
}

static void vector_map(GLint mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
}

static void init(void)
{
    GLuint name;
    static const GLfloat light_position[] = { 1.0f, 1.0f, 2.0f, 0.0f };
    make_image();
    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, sky);
    glEnable(GL_TEXTURE_2D);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHT0);

    cube_list = glGenLists(1);
    glNewList(cube_list, GL_COMPILE);
    sphere_map();
    glutSolidCube(0.9);
    glEndList();
}

static void viewport(int column, int row)
{
    int w = glutGet(GLUT_WINDOW_WIDTH) / 2, h = glutGet(GLUT_WINDOW_HEIGHT) / 2;
    glViewport(column * w, row * h, w, h);
}

static void projection(int perspective)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (perspective)
        gluPerspective(50.0, 1.0, 1.0, 20.0);
    else
        glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

static void texture_matrix_to_unit_range(void)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    viewport(0, 1);
    projection(0);
    sphere_map();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glutSolidSphere(1.7, 40, 20);

    viewport(1, 1);
    projection(0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LIGHTING);
    glFrontFace(GL_CW);
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(-0.95f, 0.3f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glScalef(1.6f, 1.6f, 1.6f);
    glutSolidTeapot(0.5);
    glPopMatrix();
    glDisable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glTranslatef(0.95f, -0.3f, 0.0f);
    glRotatef(-30.0f, 1.0f, 1.0f, 0.0f);
    glScalef(1.6f, 1.6f, 1.6f);
    glutSolidTeapot(0.5);
    glPopMatrix();
    glDisable(GL_RESCALE_NORMAL);
    glFrontFace(GL_CCW);
    glDisable(GL_LIGHTING);

    viewport(0, 0);
    projection(1);
    texture_matrix_to_unit_range();
    vector_map(GL_REFLECTION_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPushMatrix();
    glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.5, 1.2, 24, 48);
    glPopMatrix();

    viewport(1, 0);
    projection(0);
    vector_map(GL_NORMAL_MAP);
    glPushMatrix();
    glTranslatef(-0.8f, 0.6f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glutSolidSphere(1.0, 32, 16);
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.0f, -1.0f, 0.0f);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glCallList(cube_list);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 400);
    glutCreateWindow("tex_gen_sphere");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
