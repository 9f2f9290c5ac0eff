/* Compiled by tests/headers.rs against glint's include/: common GL 1.x, GLU and GLUT usage. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glut.h>
#include <GL/freeglut.h>
#include <GL/freeglut_ext.h>

static int window;
static GLuint list;
static void *font = GLUT_BITMAP_HELVETICA_18;

static void display(void)
{
    GLfloat light_pos[4] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLubyte pixel[4];
    GLint viewport[4];
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-1.0f, -1.0f, 0.0f);
    glVertex3f(1.0f, -1.0f, 0.0f);
    glVertex3f(0.0f, 1.0f, 0.0f);
    glEnd();
    glPopMatrix();
    glutSolidTeapot(1.0);
    glutWireCube(1.0);
    glutSolidSphere(1.0, 16, 16);
    glCallList(list);
    glActiveTexture(GL_TEXTURE1);
    glRasterPos2i(10, 10);
    glutBitmapCharacter(font, 'A');
    glutStrokeCharacter(GLUT_STROKE_ROMAN, 'B');
    glGetIntegerv(GL_VIEWPORT, viewport);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    if (glGetError() != GL_NO_ERROR)
        exit(1); /* exit() through <GL/glut.h>'s <stdlib.h>, as freeglut provides it */
    glutSwapBuffers();
}

/* GL 1.4 and 1.5, and names of extensions older programs use: declared by glint's gl.h, with
   the PFN types of gl.h (core) and of the system's glext.h (extensions) agreeing with them. */
static void later_versions(void)
{
    PFNGLBLENDFUNCSEPARATEPROC blend_func_separate = glBlendFuncSeparate;
    PFNGLGENBUFFERSPROC gen_buffers = glGenBuffers;
    PFNGLGENBUFFERSARBPROC gen_buffers_arb = glGenBuffersARB;
    PFNGLBUFFERDATAARBPROC buffer_data_arb = glBufferDataARB;
    PFNGLPOLYGONOFFSETEXTPROC polygon_offset_ext = glPolygonOffsetEXT;
    PFNGLWINDOWPOS2IARBPROC window_pos_arb = glWindowPos2iARB;
    GLuint buffer;
    GLfloat distance[3] = {1.0f, 0.0f, 0.0f};
    GLfloat shear[16] = {1.0f, 0.0f, 0.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    blend_func_separate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    gen_buffers(1, &buffer);
    gen_buffers_arb(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)sizeof distance, distance, GL_STATIC_DRAW);
    buffer_data_arb(GL_ARRAY_BUFFER_ARB, (GLsizeiptrARB)sizeof distance, distance, GL_STATIC_DRAW_ARB);
    polygon_offset_ext(1.0f, 0.001f);
    window_pos_arb(1, 2);
    glWindowPos2i(1, 2);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, distance);
    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, distance);
    glBlendEquationEXT(GL_FUNC_ADD_EXT);
    glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 0.0f, 1.0f);
    glLoadTransposeMatrixf(shear);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27)
        glutLeaveMainLoop();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT || key == GLUT_KEY_F1)
        glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    (void)x;
    (void)y;
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN)
        glutPostRedisplay();
}

static void timer(int value)
{
    glutTimerFunc(16, timer, value + 1);
}

int main(int argc, char **argv)
{
    PFNGLACTIVETEXTUREPROC active_texture = (PFNGLACTIVETEXTUREPROC)glutGetProcAddress("glActiveTexture");
    GLUquadric *quadric;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutInitWindowPosition(100, 100);
    window = glutCreateWindow("sample");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutTimerFunc(16, timer, 0);
    glutIdleFunc(later_versions);
    glutIdleFunc(NULL);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glutSolidTorus(0.25, 1.0, 8, 16);
    glEndList();
    quadric = gluNewQuadric();
    gluSphere(quadric, 1.0, 8, 8);
    gluDeleteQuadric(quadric);
    if (active_texture)
        active_texture(GL_TEXTURE0);
    glActiveTextureARB(GL_TEXTURE0_ARB);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_BGRA, GL_UNSIGNED_BYTE, NULL);
    if (glutGet(GLUT_WINDOW_WIDTH) <= 0 || window != glutGetWindow())
        return 1;
    glutMainLoop();
    return 0;
}
