/* tex_cube_normal: GL_NORMAL_MAP texgen into a cube map (GL 1.3), the way a course lights a
 * sphere from a "light map": each face a smooth gradient of its own, GL_MODULATE over lit
 * GLUT spheres and a torus, nearest and linear filtering, mipmapped with levels given by
 * hand. The lower row shows cube completeness: a cube with a face missing, one with a face of
 * another size, one with a face of another internal format: each incomplete, so each draws
 * untextured (lit white), as GL says; and the first made complete by its missing face. */
#include <GL/glut.h>

#define SIZE 16
static GLubyte texels[SIZE * SIZE * 4];
static GLuint names[5];

static void gradient(int f, int size, int level)
{
    int x, y;
    for (y = 0; y < size; y++)
        for (x = 0; x < size; x++) {
            GLubyte *t = texels + 4 * (y * size + x);
            t[0] = (GLubyte)(40 + 200 * x / size);
            t[1] = (GLubyte)(40 + 200 * y / size);
            t[2] = (GLubyte)(40 * f + 20 * level);
            t[3] = 255;
        }
}

static void faces(GLuint name, int skip, int odd_size, GLenum odd_format)
{
    int f, level;
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP);
    for (f = 0; f < 6; f++) {
        if (f == skip)
            continue;
        for (level = 0; (SIZE >> level) > 0; level++) {
            int size = SIZE >> level;
            if (f == 3 && odd_size && level == 0)
                size = odd_size;
            gradient(f, size, level);
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, level, f == 3 ? odd_format : GL_RGB,
                         size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        }
    }
}

static void init(void)
{
    static const GLfloat light[] = { 0.5f, 1.0f, 1.0f, 0.0f };
    glGenTextures(5, names);
    faces(names[0], -1, 0, GL_RGB);
    faces(names[1], -1, 0, GL_RGB);
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[1]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    faces(names[2], 4, 0, GL_RGB);
    faces(names[3], -1, 8, GL_RGB);
    faces(names[4], -1, 0, GL_RGBA);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_CUBE_MAP);
}

static void at(GLuint name, float x, float y, int torus)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    glPushMatrix();
    glTranslatef(x, y, -7.0f);
    glRotatef(35.0f, 1.0f, 0.4f, 0.0f);
    if (torus)
        glutSolidTorus(0.3, 0.6, 24, 32);
    else
        glutSolidSphere(0.8, 32, 16);
    glPopMatrix();
}

static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    at(names[0], -1.8f, 1.2f, 0);
    at(names[1], 0.0f, 1.2f, 0);
    at(names[0], 1.8f, 1.2f, 1);
    at(names[2], -1.8f, -1.0f, 0);
    at(names[3], 0.0f, -1.0f, 0);
    at(names[4], 1.8f, -1.0f, 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[2]);
    gradient(4, SIZE, 0);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGB, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    at(names[2], -1.8f, -2.6f, 1);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_cube_normal");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
