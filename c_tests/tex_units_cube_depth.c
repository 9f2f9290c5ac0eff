/* tex_units_cube_depth: cube maps and depth textures on texture units other than 0, as a
 * multitexture lecture combines them. Left: unit 1 alone, a cube map (each face its own
 * colour, a checker on it) looked up by per-vertex directions given with glMultiTexCoord3f,
 * GL_REPLACE, the magnification filter linear. Middle: unit 0 a 2D checker (GL_MODULATE over
 * the primary colour) and unit 2 a depth texture (a ramp of depths, GL_COMPARE_R_TO_TEXTURE,
 * GL_LEQUAL, GL_LUMINANCE) compared with an r that crosses the ramp: the lit and shadowed parts
 * modulate the checker. Right: unit 3 the depth texture without a comparison (its depths as
 * GL_INTENSITY, GL_MODULATE) and unit 1 the cube map (GL_ADD) in one primitive, the depth
 * texture's coordinates from texgen (GL_OBJECT_LINEAR on unit 3). The window's size keeps quad
 * edges and texel boundaries at least 0.2 pixel from pixel centres. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLuint names[3];

static void make_cube(void)
{
    static const GLubyte colours[6][3] = { { 230, 60, 60 }, { 60, 230, 60 }, { 60, 60, 230 }, { 230, 230, 60 }, { 60, 230, 230 }, { 230, 60, 230 } };
    static GLubyte face[8][8][3];
    int f, i, j;
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
    for (f = 0; f < 6; f++) {
        for (i = 0; i < 8; i++)
            for (j = 0; j < 8; j++) {
                int dark = (i / 2 + j / 2) % 2;
                face[i][j][0] = (GLubyte)(colours[f][0] / (dark ? 2 : 1));
                face[i][j][1] = (GLubyte)(colours[f][1] / (dark ? 2 : 1));
                face[i][j][2] = (GLubyte)(colours[f][2] / (dark ? 2 : 1));
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void make_checker_and_depths(void)
{
    static GLubyte checker[8][8][3];
    static GLfloat depths[16][16];
    int i, j;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            GLubyte v = (GLubyte)((i + j) % 2 ? 250 : 120);
            checker[i][j][0] = v;
            checker[i][j][1] = v;
            checker[i][j][2] = (GLubyte)(255 - v / 2);
        }
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++)
            depths[i][j] = (float)(i + j) / 31.0f;
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void unit(GLenum u, GLenum target, GLenum mode)
{
    glActiveTexture(u);
    glEnable(target);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
}

static void off(GLenum u, GLenum target)
{
    glActiveTexture(u);
    glDisable(target);
}

/* A quad from (x, y), 0.9 a side, with a cube direction per corner on unit 1 and (s, t, r)
 * on units 0 and 2. */
static void quad(float x, float y)
{
    static const float dirs[4][3] = { { 1.0f, -0.6f, -0.7f }, { 0.4f, -0.8f, 1.0f }, { -1.0f, 0.9f, 0.6f }, { 0.3f, 1.0f, -0.8f } };
    static const float st[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    static const float r[4] = { 0.1f, 0.9f, 0.5f, 0.3f };
    int k;
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        glColor3f(0.6f + 0.1f * k, 0.9f - 0.1f * k, 0.8f);
        glMultiTexCoord2f(GL_TEXTURE0, st[k][0] * 2, st[k][1] * 2);
        glMultiTexCoord3fv(GL_TEXTURE1, dirs[k]);
        glMultiTexCoord3f(GL_TEXTURE2, st[k][0], st[k][1], r[k]);
        glVertex2f(x + st[k][0] * 0.9f, y + st[k][1] * 0.9f);
    }
    glEnd();
}

static void display(void)
{
    GLfloat plane_s[4] = { 1.1f, 0.0f, 0.0f, -2.25f }, plane_t[4] = { 0.0f, 1.1f, 0.0f, -0.05f };
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 3.0, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[0]);
    unit(GL_TEXTURE1, GL_TEXTURE_CUBE_MAP, GL_REPLACE);
    quad(0.05f, 0.05f);
    off(GL_TEXTURE1, GL_TEXTURE_CUBE_MAP);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    unit(GL_TEXTURE0, GL_TEXTURE_2D, GL_MODULATE);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    unit(GL_TEXTURE2, GL_TEXTURE_2D, GL_MODULATE);
    quad(1.05f, 0.05f);
    off(GL_TEXTURE2, GL_TEXTURE_2D);
    off(GL_TEXTURE0, GL_TEXTURE_2D);
    /* Unit 3: the same depth texture, its depths as intensities, coordinates from texgen. */
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    unit(GL_TEXTURE3, GL_TEXTURE_2D, GL_MODULATE);
    unit(GL_TEXTURE1, GL_TEXTURE_CUBE_MAP, GL_ADD);
    quad(2.05f, 0.05f);
    off(GL_TEXTURE1, GL_TEXTURE_CUBE_MAP);
    off(GL_TEXTURE3, GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(318, 106);
    glutCreateWindow("tex_units_cube_depth");
    glGenTextures(3, names);
    make_cube();
    make_checker_and_depths();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
