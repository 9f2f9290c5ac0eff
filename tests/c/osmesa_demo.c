/*
 * An off-screen program in the manner of Mesa's osdemo: one OSMesa context with a 16-bit depth
 * buffer drawing a lit scene of GLU quadrics and a ring of quad strips into a malloc'd buffer
 * the program never clears itself, then written as PPM after glFinish.
 *
 *   osmesa_demo OUT.ppm [WIDTH HEIGHT]
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void ring(float tube, float radius, int sides, int segments)
{
    int i, j;
    for (i = 0; i < segments; i++) {
        float a0 = 6.2831853f * (float)i / (float)segments;
        float a1 = 6.2831853f * (float)(i + 1) / (float)segments;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            float b = 6.2831853f * (float)j / (float)sides;
            float r = radius + tube * cosf(b);
            glNormal3f(cosf(a1) * cosf(b), sinf(a1) * cosf(b), sinf(b));
            glVertex3f(cosf(a1) * r, sinf(a1) * r, tube * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0) * cosf(b), sinf(b));
            glVertex3f(cosf(a0) * r, sinf(a0) * r, tube * sinf(b));
        }
        glEnd();
    }
}

static void material(float r, float g, float b)
{
    const GLfloat colour[] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
}

static void draw(void)
{
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat dark[] = {0.05f, 0.05f, 0.05f, 1.0f};
    static const GLfloat from[] = {-1.0f, 2.0f, 1.5f, 0.0f};
    GLUquadric *quadric = gluNewQuadric();
    gluQuadricNormals(quadric, GLU_SMOOTH);

    glLightfv(GL_LIGHT0, GL_AMBIENT, dark);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, from);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.4, 2.4, -2.4, 2.4, -8.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

    glPushMatrix();
    glTranslatef(0.8f, 0.7f, 0.0f);
    glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
    material(0.9f, 0.7f, 0.1f);
    ring(0.25f, 0.8f, 18, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.9f, -1.1f, 0.3f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    material(0.2f, 0.8f, 0.8f);
    gluCylinder(quadric, 0.8, 0.0, 1.6, 18, 2);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.9f, -0.2f, -0.8f);
    material(0.8f, 0.2f, 0.6f);
    gluSphere(quadric, 1.1, 24, 16);
    glPopMatrix();

    glPopMatrix();
    gluDeleteQuadric(quadric);
    glFinish();
}

static int write_ppm(const char *path, const GLubyte *rgba, int width, int height)
{
    FILE *f = fopen(path, "wb");
    int x, y;
    if (!f)
        return 0;
    fprintf(f, "P6\n%d %d\n255\n", width, height);
    for (y = height - 1; y >= 0; y--)
        for (x = 0; x < width; x++)
            fwrite(rgba + 4 * (y * width + x), 1, 3, f);
    return fclose(f) == 0;
}

int main(int argc, char **argv)
{
    int width = 320, height = 240, depth, stencil, accum;
    OSMesaContext ctx;
    void *buffer;
    if (argc != 2 && argc != 4) {
        fprintf(stderr, "usage: osmesa_demo OUT.ppm [WIDTH HEIGHT]\n");
        return 2;
    }
    if (argc == 4) {
        width = atoi(argv[2]);
        height = atoi(argv[3]);
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    buffer = malloc((size_t)width * height * 4);
    if (!buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    glGetIntegerv(GL_STENCIL_BITS, &stencil);
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
    printf("depth %d, stencil %d, accum %d bits\n", depth, stencil, accum);
    draw();
    if (!write_ppm(argv[1], buffer, width, height)) {
        fprintf(stderr, "cannot write %s\n", argv[1]);
        return 1;
    }
    free(buffer);
    OSMesaDestroyContext(ctx);
    return 0;
}
