/* tex_generate_mipmap_levels: the levels GL_GENERATE_MIPMAP makes, read back with
 * glGetTexImage, for the targets and formats beyond 2D colours: 3D textures (a 4x4x4 volume,
 * an odd 5x3x3 one whose levels are samples of the level before, not box sums, and a volume
 * regenerated after glTexSubImage3D and glCopyTexSubImage3D of its base level), depth
 * textures of 16, 24 and 32 bits (2D, an odd 5x3 one, 1D, one copied from the depth buffer
 * with glCopyTexImage2D and changed by glCopyTexSubImage2D), cube maps of colours and of
 * depths, each face from its own base level, and a 1D luminance texture; a 3D depth texture
 * is GL_INVALID_OPERATION. Text mode: the lines must equal softpipe's. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>

static GLubyte texels[8 * 8 * 8 * 4];
static GLfloat depths[64];
static GLuint packed[64 * 4];

static void fill_random(unsigned seed, int count)
{
    int i;
    for (i = 0; i < count; i++) {
        seed = seed * 1103515245u + 12345u;
        texels[i] = (GLubyte)(seed >> 16);
    }
}

static void fill_depths(int step)
{
    int i;
    for (i = 0; i < 64; i++)
        depths[i] = (float)((i * step) % 64) / 63.0f;
}

static void generating(GLenum target, GLuint name)
{
    glBindTexture(target, name);
    glTexParameteri(target, GL_GENERATE_MIPMAP, GL_TRUE);
}

/* Every level after the base of the bound `target` (a face for cube maps): its size, then
 * its texels as bytes (colours) or 32-bit depths. */
static void print_levels(const char *what, GLenum target, GLenum query, int depth)
{
    int level, i;
    printf("%s\n", what);
    for (level = 1; level < 8; level++) {
        GLint w = 0, h = 0, d = 0;
        glGetTexLevelParameteriv(query, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(query, level, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(query, level, GL_TEXTURE_DEPTH, &d);
        if (w == 0)
            break;
        printf("  level %d %dx%dx%d:", level, w, h, d);
        if (depth) {
            glGetTexImage(query, level, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, packed);
            for (i = 0; i < w * h * d; i++)
                printf(" %08x", packed[i]);
        } else {
            glGetTexImage(query, level, GL_RGBA, GL_UNSIGNED_BYTE, texels);
            for (i = 0; i < w * h * d * 4; i++)
                printf("%s%02x", i % 4 ? "" : " ", texels[i]);
        }
        printf("\n");
    }
    (void)target;
    printf("  error 0x%04X\n", glGetError());
}

/* The window's lower left: depths from 0.1 to 0.9 in four quads, for the copies. */
static void draw_depths(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 4; i++) {
        float x = -1.0f + 0.25f * (i % 2), y = -1.0f + 0.25f * (i / 2), z = -0.8f + 0.5f * i;
        glBegin(GL_QUADS);
        glVertex3f(x, y, z); glVertex3f(x + 0.25f, y, z);
        glVertex3f(x + 0.25f, y + 0.25f, z + 0.1f); glVertex3f(x, y + 0.25f, z + 0.1f);
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
}

static void volumes(void)
{
    generating(GL_TEXTURE_3D, 1);
    fill_random(7, 4 * 4 * 4 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    print_levels("3D RGBA 4x4x4", GL_TEXTURE_3D, GL_TEXTURE_3D, 0);

    generating(GL_TEXTURE_3D, 2);
    fill_random(9, 5 * 3 * 3 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 5, 3, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    print_levels("3D RGB 5x3x3", GL_TEXTURE_3D, GL_TEXTURE_3D, 0);

    generating(GL_TEXTURE_3D, 3);
    fill_random(11, 8 * 4 * 2 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE_ALPHA, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    fill_random(12, 3 * 2 * 2 * 4);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 4, 1, 0, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    print_levels("3D LUMINANCE_ALPHA 8x4x2 after glTexSubImage3D", GL_TEXTURE_3D, GL_TEXTURE_3D, 0);
    glColor3ub(200, 40, 90);
    glRecti(-1, -1, 1, 1);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 2, 0, 1, 0, 0, 4, 2);
    print_levels("3D after glCopyTexSubImage3D", GL_TEXTURE_3D, GL_TEXTURE_3D, 0);

    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 4, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    printf("3D depth: error 0x%04X\n", glGetError());
}

static void depth_textures(void)
{
    static const GLenum formats[3] = { GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32 };
    static const char *names[3] = { "2D DEPTH_COMPONENT16 4x4", "2D DEPTH_COMPONENT24 4x4", "2D DEPTH_COMPONENT32 4x4" };
    int f;
    fill_depths(37);
    for (f = 0; f < 3; f++) {
        generating(GL_TEXTURE_2D, 10 + f);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
        print_levels(names[f], GL_TEXTURE_2D, GL_TEXTURE_2D, 1);
    }
    generating(GL_TEXTURE_2D, 13);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 5, 3, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    print_levels("2D DEPTH_COMPONENT 5x3", GL_TEXTURE_2D, GL_TEXTURE_2D, 1);

    generating(GL_TEXTURE_1D, 14);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT24, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    print_levels("1D DEPTH_COMPONENT24 8", GL_TEXTURE_1D, GL_TEXTURE_1D, 1);

    generating(GL_TEXTURE_2D, 15);
    draw_depths();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 4, 4, 8, 8, 0);
    print_levels("2D depth copied from the depth buffer", GL_TEXTURE_2D, GL_TEXTURE_2D, 1);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 40, 40, 4, 4);
    print_levels("2D depth after glCopyTexSubImage2D", GL_TEXTURE_2D, GL_TEXTURE_2D, 1);
}

static void cube_maps(void)
{
    int face;
    generating(GL_TEXTURE_CUBE_MAP, 20);
    for (face = 0; face < 6; face++) {
        fill_random(30 + face, 4 * 4 * 4);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    print_levels("cube RGBA +x", GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0);
    print_levels("cube RGBA -z", GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0);
    fill_random(40, 2 * 2 * 4);
    glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    print_levels("cube RGBA +y after glTexSubImage2D", GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0);

    generating(GL_TEXTURE_CUBE_MAP, 21);
    for (face = 0; face < 6; face++) {
        fill_depths(5 + 6 * face);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    }
    print_levels("cube depth +x", GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1);
    print_levels("cube depth -y", GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 1);

    generating(GL_TEXTURE_1D, 22);
    fill_random(50, 6 * 4);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    print_levels("1D LUMINANCE 6", GL_TEXTURE_1D, GL_TEXTURE_1D, 0);
}

static void display(void)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    volumes();
    depth_textures();
    cube_maps();
    glutSwapBuffers();
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("tex_generate_mipmap_levels");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
