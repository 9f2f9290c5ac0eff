/* tex_cube_reflection: environment mapping with a cube map (GL 1.3), as a course's reflection
 * assignment does it: six faces of distinct colours with a grid and a mark near each face's
 * (0, 0) corner (so a flipped or swapped face shows), GL_REFLECTION_MAP texgen for s, t and r,
 * on a GLUT sphere (left) and the teapot (right) turning under a perspective camera; the first
 * with GL_LINEAR, the second with GL_LINEAR_MIPMAP_LINEAR and GL_GENERATE_MIPMAP, and the
 * texture matrix turning the environment. Below, a flat quad whose texture coordinates are given
 * by hand as directions crossing face boundaries, under GL_NEAREST and GL_REPEAT (faces
 * sampled with the sampler's wraps, as softpipe does without seamless cube maps). */
#include <GL/glut.h>

#define FACE 32
static GLubyte face[FACE * FACE * 4];
static GLuint cube[2];

static const GLubyte colours[6][3] = {
    { 230, 60, 50 }, { 60, 200, 80 }, { 70, 90, 230 },
    { 230, 210, 60 }, { 200, 70, 210 }, { 60, 210, 210 },
};

static void make_face(int f)
{
    int x, y;
    for (y = 0; y < FACE; y++)
        for (x = 0; x < FACE; x++) {
            GLubyte *t = face + 4 * (y * FACE + x);
            int grid = x % 8 == 0 || y % 8 == 0;
            int mark = x >= 2 && x < 8 && y >= 2 && y < 5;
            int k;
            for (k = 0; k < 3; k++)
                t[k] = mark ? 255 : grid ? colours[f][k] / 3 : colours[f][k];
            t[3] = 255;
        }
}

static void init(void)
{
    int i, f;
    glGenTextures(2, cube);
    for (i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube[i]);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, i ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        if (i)
            glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
        for (f = 0; f < 6; f++) {
            make_face(f);
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, FACE, FACE, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
        }
    }
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_DEPTH_TEST);
}

static void reflective(int which, float x, float angle)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube[which]);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(x, 0.6f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    if (which == 0)
        glutSolidSphere(1.1, 40, 20);
    else
        glutSolidTeapot(0.9);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

/* A quad whose corners' coordinates are directions: the faces meet along its diagonals. */
static void direction_quad(void)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube[0]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBegin(GL_QUADS);
    glTexCoord3f(-1.0f, -1.0f, 0.6f); glVertex3f(-2.4f, -2.6f, -6.0f);
    glTexCoord3f(1.0f, -1.0f, -0.6f); glVertex3f(-0.2f, -2.6f, -6.0f);
    glTexCoord3f(1.0f, 1.0f, 0.6f); glVertex3f(-0.2f, -0.8f, -6.0f);
    glTexCoord3f(-1.0f, 1.0f, -0.6f); glVertex3f(-2.4f, -0.8f, -6.0f);
    glEnd();
    glBegin(GL_QUADS);
    glTexCoord4f(0.3f, -1.0f, -1.0f, 2.0f); glVertex3f(0.2f, -2.6f, -6.0f);
    glTexCoord4f(0.3f, 1.0f, -1.0f, 2.0f); glVertex3f(2.4f, -2.6f, -6.0f);
    glTexCoord4f(-0.3f, 1.0f, 1.0f, 2.0f); glVertex3f(2.4f, -0.8f, -6.0f);
    glTexCoord4f(-0.3f, -1.0f, 1.0f, 2.0f); glVertex3f(0.2f, -0.8f, -6.0f);
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
}

static void display(void)
{
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    reflective(0, -1.3f, 30.0f);
    reflective(1, 1.3f, -40.0f);
    direction_quad();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_cube_reflection");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
