/* point_smooth: GL_POINT_SMOOTH as softpipe draws it, in the style of the Red Book's points
 * programs: a smooth point is a disc, the pixels whose centres lie within its radius (at
 * least 1 for glPointSize's size, half an attenuated size as it is) of its centre, drawn as
 * gallium's draw module draws it (a square of two triangles, the pixels outside the circle
 * discarded). Sizes 1 to 64 (odd, even and fractional), at pixel centres and off them,
 * attenuated sizes down to half a pixel, the points of a glPolygonMode(GL_POINT) triangle, and
 * GL_POINT_SPRITE winning over GL_POINT_SMOOTH (a textured square, as Mesa draws it).
 *
 * Here blending is off and alpha is not written, so the picture is the discs alone; where the
 * coverage goes into alpha and blending shows it, point_smooth_blend (this program with BLEND)
 * differs from softpipe on purpose (README). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

#ifndef BLEND
#define BLEND 0
#endif

static void color_of(int i, float alpha)
{
    glColor4f(0.3f + 0.7f * (float)((i * 37) % 11) / 10.0f, 0.2f + 0.8f * (float)((i * 53) % 7) / 6.0f,
              0.4f + 0.6f * (float)((i * 19) % 5) / 4.0f, alpha);
}

static void point(float x, float y, float size)
{
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
}

/* A point of size 40 attenuated by 1/d^2 at eye distance `d` on the eye's axis, drawn at
 * window (x, y) (the orthographic volume moved so that the axis lands there: on the axis GL's
 * eye distance and Mesa's |z| agree, README). */
static void attenuated_point(float x, float y, float d)
{
    static const GLfloat attenuation[3] = {0.0f, 0.0f, 1.0f}, none[3] = {1.0f, 0.0f, 0.0f};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-x, 320.0 - x, -y, 320.0 - y, 0.0, 100.0);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
    glPointSize(40.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, -d);
    glEnd();
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
    glLoadIdentity();
    glOrtho(0, 320, 0, 320, -10, 10);
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    static const float small[] = {1, 1.5f, 2, 2.5f, 3, 3.5f, 4, 5, 6, 7, 7.5f, 8, 9, 10.25f};
    static const float large[] = {12, 16, 20, 24.5f, 32};
    static const float distances[] = {1.6f, 2.5f, 3.5f, 5, 6.3f, 8, 12, 30};
    static GLubyte texels[4 * 4 * 4];
    unsigned i;
    glClearColor(0.05f, 0.05f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 320, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (BLEND) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    }
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_POINT_SMOOTH);
    /* Small sizes at pixel centres, then off them and at pixel corners. */
    for (i = 0; i < sizeof small / sizeof small[0]; i++) {
        color_of(i, 1.0f);
        point(10.5f + 22.0f * i, 305.5f, small[i]);
        point(10.0f + 22.0f * i + 0.25f * (i % 3), 282.0f + 0.3f * (i % 2), small[i]);
    }
    /* Translucent ones: the coverage multiplies the colour's alpha. */
    for (i = 0; i < sizeof small / sizeof small[0]; i++) {
        color_of(i + 3, 0.6f);
        point(10.5f + 22.0f * i + 0.4f, 259.5f - 0.2f * (i % 3), small[i]);
    }
    /* Large ones, one overlapping the next. */
    for (i = 0; i < sizeof large / sizeof large[0]; i++) {
        color_of(i + 5, i % 2 ? 0.8f : 1.0f);
        point(20.5f + 44.0f * i + 0.3f * i, 220.5f - 0.45f * i, large[i]);
    }
    color_of(11, 1.0f);
    point(70.25f, 150.75f, 48);
    color_of(12, 0.7f);
    point(150.5f, 150.5f, 64);
    color_of(13, 1.0f);
    point(250.0f, 150.0f, 63.5f);
    /* Attenuated sizes 40/d^2: 15.6 down to 0.04. */
    for (i = 0; i < sizeof distances / sizeof distances[0]; i++) {
        color_of(i + 7, 1.0f);
        attenuated_point(20.5f + 25.0f * i + 0.3f * (i % 2), 90.5f, distances[i]);
    }
    /* The vertices of an unfilled triangle, smooth points of size 7. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(7);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex2f(230.5f, 60.5f);
    glColor3f(0, 1, 0.5f);
    glVertex2f(300.3f, 70.2f);
    glColor3f(0.5f, 0, 1);
    glVertex2f(260.7f, 105.4f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* GL_POINT_SPRITE wins: a textured square, smooth or not. */
    for (i = 0; i < 16; i++) {
        texels[4 * i] = (GLubyte)(i * 16);
        texels[4 * i + 1] = (GLubyte)(255 - i * 16);
        texels[4 * i + 2] = (GLubyte)((i & 1) ? 255 : 60);
        texels[4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_POINT_SPRITE);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    glColor4f(1, 1, 1, 0.5f);
    point(30.5f, 30.5f, 24);
    glDisable(GL_POINT_SPRITE);
    glDisable(GL_TEXTURE_2D);
    /* Smooth again after the sprite, at the window's edges (the centres inside). */
    color_of(2, 1.0f);
    point(70.5f, 2.5f, 16);
    point(318.5f, 30.5f, 20);
    point(100.5f, 45.5f, 17);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 320);
    glutCreateWindow("smooth points");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
