/* tex_anisotropic_3d_cube: GL_EXT_texture_filter_anisotropic on 3D textures and cube maps,
 * which softpipe filters as it filters 2D textures: the footprint from the steps of s and t
 * (for cube maps, of the face coordinates), the level from its minor axis, an elliptical
 * weighted average of the nearest texels of that level (of the slice r selects, of the face
 * the direction selects). Top: a floor receding to the horizon with a mipmapped 16x16x8
 * random volume at a constant r, GL_TEXTURE_MAX_ANISOTROPY_EXT 1 (trilinear), 4 and 16.
 * Bottom: a wall and a floor textured by a mipmapped cube map of random faces, their
 * directions spanning the +z and -y faces, anisotropy 1 and 16; a floor with a mipmapped
 * depth texture of rings compared with r (GL_LEQUAL), anisotropy 16: softpipe filters the depths
 * anisotropically, then compares. r is constant across the
 * volume's floor: softpipe reads each texel of the average at the r of another pixel of the
 * quad (see README), which only a slice boundary inside a quad would show. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <math.h>

static GLubyte texels[16 * 16 * 8 * 4];
static GLfloat depths[64 * 64];

static void fill_random(unsigned seed, int count)
{
    int i;
    for (i = 0; i < count; i++) {
        seed = seed * 1103515245u + 12345u;
        texels[i] = (GLubyte)(seed >> 16);
    }
}

static void init(void)
{
    int face;
    glBindTexture(GL_TEXTURE_3D, 1);
    glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
    fill_random(5, 16 * 16 * 8 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 2);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    for (face = 0; face < 6; face++) {
        fill_random(10 + face, 32 * 32 * 4);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 3);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    for (face = 0; face < 64 * 64; face++) {
        float dx = face % 64 - 20.0f, dy = face / 64 - 30.0f;
        depths[face] = 0.5f + 0.45f * sinf((dx * dx + dy * dy) * 0.02f);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 64, 64, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 16);
}

static void perspective(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / h, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void volume_floor(float anisotropy, int x)
{
    glBindTexture(GL_TEXTURE_3D, 1);
    glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    glEnable(GL_TEXTURE_3D);
    perspective(x, 130, 84, 124);
    glTranslatef(0, -1, 0);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.4f); glVertex3f(-2, 0, -1);
    glTexCoord3f(2, 0, 0.4f); glVertex3f(2, 0, -1);
    glTexCoord3f(2, 24, 0.4f); glVertex3f(2, 0, -50);
    glTexCoord3f(0, 24, 0.4f); glVertex3f(-2, 0, -50);
    glEnd();
    glDisable(GL_TEXTURE_3D);
}

static void cube_room(float anisotropy, int x)
{
    glBindTexture(GL_TEXTURE_CUBE_MAP, 2);
    glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    glEnable(GL_TEXTURE_CUBE_MAP);
    perspective(x, 4, 84, 122);
    glTranslatef(0, -1, 0);
    glBegin(GL_QUADS);
    /* the floor: directions from -y towards +z */
    glTexCoord3f(-0.9f, -1, 0.2f); glVertex3f(-2, 0, -1);
    glTexCoord3f(0.9f, -1, 0.2f); glVertex3f(2, 0, -1);
    glTexCoord3f(0.9f, -1, 0.97f); glVertex3f(2, 0, -40);
    glTexCoord3f(-0.9f, -1, 0.97f); glVertex3f(-2, 0, -40);
    /* a wall along the right, its directions on +z */
    glTexCoord3f(0.3f, -0.6f, 1); glVertex3f(2, 0, -1);
    glTexCoord3f(0.95f, -0.6f, 1); glVertex3f(2, 0, -40);
    glTexCoord3f(0.95f, 0.7f, 1); glVertex3f(2, 3, -40);
    glTexCoord3f(0.3f, 0.7f, 1); glVertex3f(2, 3, -1);
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
}

static void depth_floor(int x)
{
    glBindTexture(GL_TEXTURE_2D, 3);
    glEnable(GL_TEXTURE_2D);
    perspective(x, 4, 84, 122);
    glTranslatef(0, -1, 0);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.5f); glVertex3f(-2, 0, -1);
    glTexCoord3f(2, 0, 0.5f); glVertex3f(2, 0, -1);
    glTexCoord3f(2, 24, 0.5f); glVertex3f(2, 0, -50);
    glTexCoord3f(0, 24, 0.5f); glVertex3f(-2, 0, -50);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void display(void)
{
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    volume_floor(1, 2);
    volume_floor(4, 87);
    volume_floor(16, 172);
    cube_room(1, 2);
    cube_room(16, 87);
    depth_floor(172);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_anisotropic_3d_cube");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
