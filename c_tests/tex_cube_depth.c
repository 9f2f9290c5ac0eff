/* tex_cube_depth: depth cube maps (GL_DEPTH_COMPONENT faces, as Mesa takes them in its 3.3
 * compatibility context). Each face holds rings of depths with a patch of depth 1.0; faces
 * +x and -y are copied from the depth buffer with glCopyTexImage2D. Spheres with
 * GL_REFLECTION_MAP texgen show: the depths (GL_DEPTH_TEXTURE_MODE GL_LUMINANCE, linear),
 * GL_COMPARE_R_TO_TEXTURE with GL_LEQUAL (GL_INTENSITY), GL_NOTEQUAL (GL_ALPHA, blended over a
 * red quad), and GL_GEQUAL on a sphere whose q is 2 (texture matrix): the fixed-function
 * program takes a cube map's reference from q divided by q, so the comparisons see 1.0,
 * whatever r is, as softpipe shows. Below: the six faces unfolded (nearest, GL_LUMINANCE). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLfloat depths[16 * 16];

static void fill_depths(int face)
{
    int x, y;
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            float dx = x - 4.0f - face, dy = y - 9.0f + face * 0.5f;
            float r = (dx * dx + dy * dy) / 256.0f;
            int patch = x >= 10 && x < 14 && y >= 2 + face && y < 6 + face;
            depths[y * 16 + x] = patch ? 1.0f : (r * 5.0f) - (int)(r * 5.0f);
        }
}

/* The depth buffer's lower left 16x16, drawn for the copies: a slanted quad and a triangle. */
static void draw_depth_source(float tilt)
{
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, -90); glVertex3f(16, 0, tilt); glVertex3f(16, 11, tilt); glVertex3f(0, 11, -90);
    glEnd();
    glBegin(GL_TRIANGLES);
    glVertex3f(2, 9, 60); glVertex3f(14, 12, -60); glVertex3f(5, 16, 0);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
}

static void init(void)
{
    int face;
    glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
    for (face = 0; face < 6; face++) {
        fill_depths(face);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_DEPTH_COMPONENT24, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void copy_faces(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    draw_depth_source(40);
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT24, 0, 0, 16, 16, 0);
    draw_depth_source(-30);
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_DEPTH_COMPONENT24, 0, 0, 16, 16, 0);
    glClear(GL_DEPTH_BUFFER_BIT);
}

static void sphere(float x, float y, float q)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(q, q, q);
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(x, y, 0);
    glRotatef(25, 1, 0.3f, 0);
    glutSolidSphere(50, 48, 36);
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void compare(GLenum func, GLenum mode)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, func ? GL_COMPARE_R_TO_TEXTURE : GL_NONE);
    if (func)
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_FUNC, func);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, mode);
}

/* Face `face` at (x, y), 30 pixels a side: directions through the face's texel centres. */
static void show_face(int face, float x, float y)
{
    static const float axes[6][3][3] = {
        { { 1, 0, 0 }, { 0, 0, -1 }, { 0, -1, 0 } }, { { -1, 0, 0 }, { 0, 0, 1 }, { 0, -1, 0 } },
        { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } }, { { 0, -1, 0 }, { 1, 0, 0 }, { 0, 0, -1 } },
        { { 0, 0, 1 }, { 1, 0, 0 }, { 0, -1, 0 } }, { { 0, 0, -1 }, { -1, 0, 0 }, { 0, -1, 0 } },
    };
    const float (*a)[3] = axes[face];
    int corner;
    static const float sc[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBegin(GL_QUADS);
    for (corner = 0; corner < 4; corner++) {
        float u = sc[corner][0] * 0.97f, v = sc[corner][1] * 0.97f;
        glTexCoord3f(a[0][0] + u * a[1][0] + v * a[2][0], a[0][1] + u * a[1][1] + v * a[2][1], a[0][2] + u * a[1][2] + v * a[2][2]);
        glVertex2f(x + (sc[corner][0] + 1) * 15, y + (1 - sc[corner][1]) * 15);
    }
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
}

static void display(void)
{
    int face;
    glClearColor(0.15f, 0.2f, 0.3f, 1.0f);
    copy_faces();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    compare(0, GL_LUMINANCE);
    sphere(64, 192, 1);
    compare(GL_LEQUAL, GL_INTENSITY);
    sphere(192, 192, 1);
    glColor3f(0.9f, 0.2f, 0.1f);
    glRecti(70, 30, 128, 128);
    glColor3f(1, 1, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    compare(GL_NOTEQUAL, GL_ALPHA);
    sphere(64, 80, 1);
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    compare(GL_GEQUAL, GL_LUMINANCE);
    sphere(192, 80, 2);
    compare(0, GL_LUMINANCE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (face = 0; face < 6; face++)
        show_face(face, 8 + 41 * face, 2);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_cube_depth");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
