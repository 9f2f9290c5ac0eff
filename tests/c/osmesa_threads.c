/*
 * Two threads, each with its own OSMesa context and buffer, draw different scenes at the same
 * time (a barrier starts them together; each draws its scene FRAMES times), and a third thread
 * with no context calls GL meanwhile, which must change nothing. Each scene uses display list
 * 1, with different contents in each context, and its own state. Writes both images as PPM.
 *
 *   osmesa_threads LIT.ppm FLAT.ppm
 *
 * Prints the file OSMesaMakeCurrent was loaded from (so a test can tell glint from Mesa), and
 * exits 1 if a check fails: a thread sees another thread's context, or a thread with no
 * context gets a string or an error from GL.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FRAMES 40

static pthread_barrier_t start;
static int failures;
static pthread_mutex_t failure_lock = PTHREAD_MUTEX_INITIALIZER;

static void fail(const char *what)
{
    pthread_mutex_lock(&failure_lock);
    fprintf(stderr, "osmesa_threads: %s\n", what);
    failures++;
    pthread_mutex_unlock(&failure_lock);
}

struct scene {
    int width, height;
    const char *path;
    void (*define_list)(void);
    void (*set_up)(void);
    void (*draw)(int frame);
};

/* A lit, smooth-shaded fan of quads (a ring) in list 1, turned a little each frame. */
static void lit_list(void)
{
    int i;
    glNewList(1, GL_COMPILE);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 48; i++) {
        float a = (float)i / 48.0f * 6.2831853f;
        float c = cosf(a), s = sinf(a);
        glNormal3f(c, s, 0.6f);
        glVertex3f(0.45f * c, 0.45f * s, 0.2f);
        glNormal3f(c, s, -0.6f);
        glVertex3f(0.9f * c, 0.9f * s, -0.2f);
    }
    glEnd();
    glEndList();
}

static void lit_set_up(void)
{
    static const GLfloat position[] = {0.5f, 1.0f, 2.0f, 0.0f};
    static const GLfloat diffuse[] = {0.9f, 0.6f, 0.2f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
}

static void lit_draw(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(40.0f + (float)frame, 1.0f, 0.3f, 0.0f);
    glCallList(1);
}

/* Flat, blended triangles in list 1, with no lighting and no depth test. */
static void flat_list(void)
{
    int i;
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 12; i++) {
        float x = -0.9f + 0.15f * (float)i;
        glColor4f(1.0f - 0.08f * (float)i, 0.2f + 0.06f * (float)i, 0.5f, 0.6f);
        glVertex2f(x, -0.8f);
        glVertex2f(x + 0.4f, -0.8f);
        glVertex2f(x + 0.2f, 0.7f - 0.05f * (float)i);
    }
    glEnd();
    glEndList();
}

static void flat_set_up(void)
{
    glShadeModel(GL_FLAT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(0.9f, 0.9f, 0.8f, 1.0f);
}

static void flat_draw(int frame)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.002f * (float)frame, 0.0f, 0.0f);
    glCallList(1);
}

static void write_ppm(const char *path, const unsigned char *rgba, int width, int height)
{
    FILE *f = fopen(path, "wb");
    int x, y;
    if (!f) {
        fail("cannot write an image");
        return;
    }
    fprintf(f, "P6\n%d %d\n255\n", width, height);
    for (y = height - 1; y >= 0; y--)
        for (x = 0; x < width; x++)
            fwrite(rgba + 4 * (y * width + x), 1, 3, f);
    fclose(f);
}

static void *draw_scene(void *arg)
{
    const struct scene *scene = arg;
    unsigned char *buffer = calloc((size_t)scene->width * scene->height, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    int frame;
    if (!buffer || !ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, scene->width, scene->height)) {
        fail("no context");
        return NULL;
    }
    scene->define_list();
    scene->set_up();
    pthread_barrier_wait(&start);
    for (frame = 0; frame < FRAMES; frame++) {
        scene->draw(frame);
        glFlush();
        if (OSMesaGetCurrentContext() != ctx)
            fail("a thread saw another thread's context");
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        fail("a GL error");
    write_ppm(scene->path, buffer, scene->width, scene->height);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return NULL;
}

/* A thread with no current context: every call must be a no-op. */
static void *without_context(void *arg)
{
    int i;
    GLint viewport[4] = {-7, -7, -7, -7};
    (void)arg;
    pthread_barrier_wait(&start);
    for (i = 0; i < FRAMES; i++) {
        glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glNewList(1, GL_COMPILE);
        glEndList();
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0f, -1.0f);
        glVertex2f(1.0f, -1.0f);
        glVertex2f(0.0f, 1.0f);
        glEnd();
        glFinish();
    }
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (glGetString(GL_VERSION) != NULL || glGetError() != GL_NO_ERROR || viewport[0] != -7)
        fail("a thread with no context got an answer from GL");
    if (OSMesaGetCurrentContext() != NULL)
        fail("a thread with no context has one");
    return NULL;
}

int main(int argc, char **argv)
{
    struct scene lit = {160, 120, NULL, lit_list, lit_set_up, lit_draw};
    struct scene flat = {128, 96, NULL, flat_list, flat_set_up, flat_draw};
    pthread_t threads[3];
    Dl_info info;
    int i;
    if (argc != 3) {
        fprintf(stderr, "usage: osmesa_threads LIT.ppm FLAT.ppm\n");
        return 2;
    }
    lit.path = argv[1];
    flat.path = argv[2];
    if (dladdr((void *)OSMesaMakeCurrent, &info) && info.dli_fname)
        printf("OSMesaMakeCurrent from %s\n", info.dli_fname);
    pthread_barrier_init(&start, NULL, 3);
    pthread_create(&threads[0], NULL, draw_scene, &lit);
    pthread_create(&threads[1], NULL, draw_scene, &flat);
    pthread_create(&threads[2], NULL, without_context, NULL);
    for (i = 0; i < 3; i++)
        pthread_join(threads[i], NULL);
    return failures ? 1 : 0;
}
