/* tex_generate_mipmap_3d_cube_depth: GL_GENERATE_MIPMAP beyond 2D colour textures, drawn.
 * Each texture has the parameter set before its base level is given; single levels are shown
 * magnified (GL_TEXTURE_MIN_LOD = GL_TEXTURE_MAX_LOD = the level, nearest filtering):
 * - row 1: levels 1 and 2 of a 16x16x8 volume of random texels (a slice of each), level 1 of
 *   a volume regenerated after glTexSubImage3D of its base level; the random volume is also
 *   on a floor receding to the horizon (GL_LINEAR_MIPMAP_LINEAR, the level from s, t and r);
 * - row 2: levels 1 and 2 of a 16x16 depth texture (GL_DEPTH_TEXTURE_MODE GL_LUMINANCE),
 *   level 1 again compared with r (GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, r from 0 to 1 across
 *   the square), and a depth texture copied from the depth buffer with glCopyTexImage2D,
 *   level 2;
 * - row 3: a cube map of six random faces, mipmapped, on a GLUT sphere with
 *   GL_REFLECTION_MAP texgen; a cube map of depths, mipmapped, on a sphere with GL_NORMAL_MAP
 *   texgen (the depths as luminance), and the random volume on a floor.
 * Row 1 ends with level 1 of a 1D depth texture. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte texels[16 * 16 * 8 * 4];
static GLfloat depths[16 * 16];
static GLuint names[8];

static void fill_random(unsigned seed, int count)
{
    int i;
    for (i = 0; i < count; i++) {
        seed = seed * 1103515245u + 12345u;
        texels[i] = (GLubyte)(seed >> 16);
    }
}

/* Rings of depth around a centre that moves with `phase`. */
static void fill_depths(int size, float phase)
{
    int x, y;
    for (y = 0; y < size; y++)
        for (x = 0; x < size; x++) {
            float dx = x - size * (0.3f + 0.4f * phase), dy = y - size * 0.45f;
            float r = (dx * dx + dy * dy) / (size * size);
            depths[y * size + x] = (r * 7.0f) - (int)(r * 7.0f);
        }
}

static void generating(GLenum target, GLuint name)
{
    glBindTexture(target, name);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_GENERATE_MIPMAP, GL_TRUE);
}

static void draw_depth_source(void)
{
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 90); glVertex3f(32, 0, -90); glVertex3f(0, 32, 20);
    glVertex3f(32, 0, 50); glVertex3f(32, 32, -70); glVertex3f(0, 32, -20);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
}

static void init(void)
{
    int face;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(8, names);

    generating(GL_TEXTURE_3D, names[0]);
    fill_random(7, 16 * 16 * 8 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_3D, names[1]);
    fill_random(8, 8 * 8 * 4 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    fill_random(9, 5 * 3 * 2 * 4);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 2, 4, 1, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    generating(GL_TEXTURE_2D, names[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    fill_depths(16, 0.5f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);

    generating(GL_TEXTURE_CUBE_MAP, names[3]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (face = 0; face < 6; face++) {
        fill_random(20 + face, 16 * 16 * 4);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }

    generating(GL_TEXTURE_CUBE_MAP, names[4]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (face = 0; face < 6; face++) {
        fill_depths(16, face / 5.0f);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_DEPTH_COMPONENT16, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    }

    generating(GL_TEXTURE_1D, names[5]);
    fill_depths(16, 0.2f);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths + 16 * 7);
}

static void copied_depth_texture(void)
{
    generating(GL_TEXTURE_2D, names[6]);
    draw_depth_source();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 32, 32, 0);
    glClear(GL_DEPTH_BUFFER_BIT);
}

static void square(float x, float y, float size, float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0); glVertex2f(x, y);
    glTexCoord3f(1, 0, r1); glVertex2f(x + size, y);
    glTexCoord3f(1, 1, r1); glVertex2f(x + size, y + size);
    glTexCoord3f(0, 1, r0); glVertex2f(x, y + size);
    glEnd();
}

/* Level `level` of the bound texture of `target`, magnified on a square at depth r. */
static void show_level(GLenum target, int level, float x, float y, float size, float r)
{
    glTexParameterf(target, GL_TEXTURE_MIN_LOD, (float)level);
    glTexParameterf(target, GL_TEXTURE_MAX_LOD, (float)level);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glEnable(target);
    square(x, y, size, r, r);
    glDisable(target);
}

static void floor_volume(void)
{
    glBindTexture(GL_TEXTURE_3D, names[0]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MAX_LOD, 1000.0f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_3D);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(0.0f, -1.5f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.1f); glVertex3f(-2, 0, -1.5f);
    glTexCoord3f(3, 0, 0.1f); glVertex3f(2, 0, -1.5f);
    glTexCoord3f(3, 30, 2.7f); glVertex3f(2, 0, -60.0f);
    glTexCoord3f(0, 30, 2.7f); glVertex3f(-2, 0, -60.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_3D);
}

/* A GLUT sphere at (x, y) of radius `radius` pixels, its cube map chosen by texgen `mode`. */
static void cube_sphere(GLuint name, GLenum mode, float x, float y, float radius)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glPushMatrix();
    glTranslatef(x, y, 0);
    glRotatef(30, 1, 0.5f, 0);
    glutSolidSphere(radius, 40, 30);
    glPopMatrix();
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
}

static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    copied_depth_texture();
    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glBindTexture(GL_TEXTURE_3D, names[0]);
    show_level(GL_TEXTURE_3D, 1, 4, 196, 56, 0.3f);
    show_level(GL_TEXTURE_3D, 2, 67, 196, 56, 0.6f);
    glBindTexture(GL_TEXTURE_3D, names[1]);
    show_level(GL_TEXTURE_3D, 1, 130, 196, 56, 0.7f);
    glBindTexture(GL_TEXTURE_1D, names[5]);
    show_level(GL_TEXTURE_1D, 1, 193, 196, 56, 0.5f);

    glBindTexture(GL_TEXTURE_2D, names[2]);
    show_level(GL_TEXTURE_2D, 1, 4, 136, 56, 0.5f);
    show_level(GL_TEXTURE_2D, 2, 67, 136, 56, 0.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1);
    glEnable(GL_TEXTURE_2D);
    square(130, 136, 56, 0.1f, 0.9f);
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, names[6]);
    show_level(GL_TEXTURE_2D, 2, 193, 136, 56, 0.5f);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_DEPTH_TEST);
    cube_sphere(names[3], GL_REFLECTION_MAP, 34, 100, 29);
    glBindTexture(GL_TEXTURE_CUBE_MAP, names[4]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    cube_sphere(names[4], GL_NORMAL_MAP, 97, 100, 29);
    glDisable(GL_DEPTH_TEST);

    glViewport(132, 4, 120, 120);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    floor_volume();
    glViewport(0, 0, 256, 256);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_generate_mipmap_3d_cube_depth");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
