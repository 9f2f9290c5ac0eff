/* point_params: glPointParameter{f,i}{,v} (core, ARB and EXT names). Rows of
 * points going away from the eye, each row with its own distance attenuation
 * (constant, linear, quadratic) and size bounds; rows with the bounds alone
 * (no attenuation: glPointSize clamped to them); a row from a list; and a row
 * after glPopAttrib restored GL_POINT_BIT. Every point lies on the eye's axis
 * (x = y = 0, a viewport of its own placing it), where GL's eye distance is
 * the |z| that Mesa takes for it; tests in src/vertex/points.rs pin the
 * distance off the axis. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

/* Ten points at increasing distances, centred at window (12 + 24 i, y). */
static void row(int y, float size)
{
    int i;
    glPointSize(size);
    for (i = 0; i < 10; i++) {
        glViewport(12 + 24 * i - 16, y - 16, 32, 32);
        glBegin(GL_POINTS);
        glColor3f(1.0f - i * 0.08f, 0.3f + i * 0.07f, 0.5f);
        glVertex3f(0.0f, 0.0f, -1.2f - 1.7f * i);
        glEnd();
    }
}

static void display(void)
{
    static const GLfloat constant[3] = {0.25f, 0.0f, 0.0f};
    static const GLfloat linear[3] = {0.0f, 0.5f, 0.0f};
    static const GLfloat quadratic[3] = {0.0f, 0.0f, 0.3f};
    static const GLint mixed[3] = {1, 1, 0};
    static const GLfloat off[3] = {1.0f, 0.0f, 0.0f};
    glClearColor(0.1, 0.1, 0.12, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    row(244, 6.0f);  /* no attenuation */
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, constant);
    row(224, 6.0f);  /* twice the size everywhere */
    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, linear);
    row(204, 16.0f);
    glPointParameterfvEXT(GL_DISTANCE_ATTENUATION_EXT, quadratic);
    row(184, 20.0f);
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, mixed);
    glPointParameterf(GL_POINT_SIZE_MIN, 3.0f);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    row(164, 24.0f);  /* between 3 and 9 */
    glPointParameterfARB(GL_POINT_SIZE_MIN_ARB, 0.0f);
    glPointParameterfEXT(GL_POINT_SIZE_MAX_EXT, 100.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 8.0f);  /* no multisampling: no fade */
    row(144, 24.0f);
    /* Bounds alone: glPointSize is clamped to them. */
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, off);
    glPointParameterf(GL_POINT_SIZE_MAX, 4.0f);
    row(124, 10.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 100.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 7.0f);
    row(104, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    /* A list records glPointParameter. */
    glNewList(1, GL_COMPILE);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear);
    glPointParameterf(GL_POINT_SIZE_MAX, 12.0f);
    glEndList();
    row(84, 14.0f);  /* not yet */
    glCallList(1);
    row(64, 14.0f);
    /* glPushAttrib(GL_POINT_BIT) saves the parameters. */
    glPushAttrib(GL_POINT_BIT);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    glPointParameterf(GL_POINT_SIZE_MAX, 40.0f);
    row(44, 30.0f);
    glPopAttrib();
    row(24, 30.0f);  /* linear and at most 12 again */
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("point parameters");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
