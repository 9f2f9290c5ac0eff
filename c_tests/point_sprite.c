/* point_sprite: GL_POINT_SPRITE (ARB_point_sprite, GL 2.0) as softpipe draws it: a point is a
 * square of its size whose texture coordinates, on each unit with GL_COORD_REPLACE, run from
 * 0 to 1 across it (s left to right, t from the top under GL_POINT_SPRITE_COORD_ORIGIN
 * GL_UPPER_LEFT, from the bottom under GL_LOWER_LEFT); the units without keep the point's
 * coordinates. Sizes 1 to 31 (odd, even and fractional), a point at a pixel corner, a
 * textured point with GL_COORD_REPLACE off, two units one of which replaces, an attenuated size,
 * sprites clipped at the window's edge, and GL_POINT_SPRITE off again. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <stdio.h>

static GLubyte texels[8 * 8 * 4];

static void make_texture(GLuint name, int unit)
{
    int i;
    for (i = 0; i < 64; i++) {
        int x = i % 8, y = i / 8;
        texels[4 * i] = (GLubyte)(x * 32 + 16);
        texels[4 * i + 1] = (GLubyte)(y * 32 + 16);
        texels[4 * i + 2] = (GLubyte)(((x + y) & 1) ? 255 : 40 * unit);
        texels[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void point(float x, float y, float size)
{
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
}

static void display(void)
{
    static const float sizes[] = {1, 2, 3, 4, 5, 6.5f, 8, 9.25f, 12, 15.5f, 16, 20, 24, 31};
    static const GLfloat attenuation[3] = {0.0f, 0.0f, 1.0f};
    unsigned i;
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    make_texture(1, 0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_POINT_SPRITE);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    /* Row 1: sizes, points at pixel centres. */
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        point(10.5f + 17.0f * i, 240.5f, sizes[i]);
    /* Row 2: at pixel corners and in between. */
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        point(10.0f + 17.0f * i + 0.25f * (i % 3), 205.0f + 0.3f * (i % 2), sizes[i]);
    /* Row 3: the lower-left origin. */
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++)
        point(10.5f + 17.0f * i, 170.5f, sizes[i]);
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
    /* Row 4: GL_COORD_REPLACE off: the point's own coordinates. */
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
    glTexCoord2f(0.3f, 0.6f);
    point(20.5f, 130.5f, 16);
    glTexCoord2f(0.9f, 0.1f);
    point(50.5f, 130.5f, 16);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    /* Two units, the second replacing, modulated over the first. */
    glActiveTexture(GL_TEXTURE1);
    make_texture(2, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
    glTexCoord2f(0.7f, 0.2f);
    point(90.5f, 130.5f, 20);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    point(130.5f, 130.5f, 20);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    /* An attenuated size (40 / 1.6), the point on the eye's axis, where GL's eye distance and
     * Mesa's |z| agree (README). */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-200, 56, -90, 166, -10, 10);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
    glPointSize(40.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, -1.6f);
    glEnd();
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    {
        static const GLfloat one[3] = {1, 0, 0};
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, one);
    }
    /* Clipped at the window's edges (the centres inside). */
    point(2.5f, 40.5f, 16);
    point(253.5f, 40.5f, 16);
    point(128.5f, 1.5f, 16);
    /* Off again: textured square points with the current coordinates. */
    glDisable(GL_POINT_SPRITE);
    glTexCoord2f(0.6f, 0.6f);
    point(60.5f, 40.5f, 16);
    point(90.5f, 40.5f, 7);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("point sprites");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
