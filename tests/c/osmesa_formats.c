/*
 * One scene drawn by OSMesa into the caller's buffer in every format and type OSMesa 11.2
 * takes, with OSMESA_Y_UP and OSMESA_ROW_LENGTH, and read back with OSMesaGetDepthBuffer and
 * OSMesaGetColorBuffer. Each buffer is written raw to DIR/NAME.raw; what the OSMesa calls
 * answer is printed, one fact a line, for a test to compare with Mesa's.
 *
 *   osmesa_formats DIR
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

static const char *dir;

static void scene(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.75);
    glClearStencil(5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex3f(-0.9f, -0.9f, 0.0f);
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glVertex3f(0.9f, -0.6f, 0.0f);
    glColor4f(0.0f, 0.3f, 1.0f, 0.0f);
    glVertex3f(-0.2f, 0.9f, 0.0f);
    glEnd();
    /* Behind the depth clear (window depth 0.95): never drawn. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, 0.9f);
    glVertex3f(1.0f, -1.0f, 0.9f);
    glVertex3f(1.0f, 1.0f, 0.9f);
    glVertex3f(-1.0f, 1.0f, 0.9f);
    glEnd();
}

static void write_raw(const char *name, const void *bytes, size_t size)
{
    char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s.raw", dir, name);
    f = fopen(path, "wb");
    if (!f || fwrite(bytes, 1, size, f) != size) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(2);
    }
    fclose(f);
}

struct case_ {
    const char *name;
    GLenum format, type;
    int bytes_per_pixel;
};

static const struct case_ cases[] = {
    {"rgba-ubyte", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4},
    {"bgra-ubyte", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4},
    {"argb-ubyte", OSMESA_ARGB, GL_UNSIGNED_BYTE, 4},
    {"rgb-ubyte", OSMESA_RGB, GL_UNSIGNED_BYTE, 3},
    {"bgr-ubyte", OSMESA_BGR, GL_UNSIGNED_BYTE, 3},
    {"rgb565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2},
    {"rgba-ushort", OSMESA_RGBA, GL_UNSIGNED_SHORT, 8},
    {"bgra-ushort", OSMESA_BGRA, GL_UNSIGNED_SHORT, 8},
    {"argb-ushort", OSMESA_ARGB, GL_UNSIGNED_SHORT, 8},
    {"rgb-ushort", OSMESA_RGB, GL_UNSIGNED_SHORT, 6},
    {"rgba-float", OSMESA_RGBA, GL_FLOAT, 16},
    {"bgra-float", OSMESA_BGRA, GL_FLOAT, 16},
    {"argb-float", OSMESA_ARGB, GL_FLOAT, 16},
    {"rgb-float", OSMESA_RGB, GL_FLOAT, 12},
    /* Refused by every OSMesa. */
    {"rgba-565", OSMESA_RGBA, GL_UNSIGNED_SHORT_5_6_5, 2},
    {"rgb565-ubyte", OSMESA_RGB_565, GL_UNSIGNED_BYTE, 2},
    {"rgba-int", OSMESA_RGBA, GL_INT, 16},
    {"index-ubyte", OSMESA_COLOR_INDEX, GL_UNSIGNED_BYTE, 1},
};

/* Draws the scene in one format and type; the buffer starts as 0x5a bytes. */
static void one_format(const struct case_ *c)
{
    size_t size = (size_t)W * H * c->bytes_per_pixel;
    unsigned char *buffer = malloc(size);
    OSMesaContext ctx = OSMesaCreateContext(c->format, NULL);
    GLboolean ok;
    memset(buffer, 0x5a, size);
    ok = ctx && OSMesaMakeCurrent(ctx, buffer, c->type, W, H);
    printf("%s made current: %d\n", c->name, ok);
    if (ok) {
        GLint type = 0, format = 0;
        OSMesaGetIntegerv(OSMESA_TYPE, &type);
        OSMesaGetIntegerv(OSMESA_FORMAT, &format);
        printf("%s type %#x format %#x\n", c->name, type, format);
        scene();
        glFinish();
        write_raw(c->name, buffer, size);
    }
    if (ctx) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    free(buffer);
}

/* OSMESA_Y_UP off and a row length of W + 5: the rows go top first, 5 pixels apart. */
static void layouts(void)
{
    size_t flipped_size = (size_t)W * H * 4, padded_size = (size_t)(W + 5) * H * 4;
    unsigned char *flipped = calloc(flipped_size, 1), *padded = malloc(padded_size);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLint value = -1;
    memset(padded, 0x33, padded_size);
    OSMesaMakeCurrent(ctx, flipped, GL_UNSIGNED_BYTE, W, H);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaGetIntegerv(OSMESA_Y_UP, &value);
    printf("y up after 0: %d\n", value);
    scene();
    glFinish();
    write_raw("rgba-y-down", flipped, flipped_size);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaMakeCurrent(ctx, padded, GL_UNSIGNED_BYTE, W, H);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + 5);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &value);
    printf("row length: %d\n", value);
    /* Rebinding copies nothing: the scene is drawn again. */
    scene();
    glFinish();
    write_raw("rgba-row-length", padded, padded_size);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(flipped);
    free(padded);
}

/* The depth buffer in the layout each request of bits gives. */
static void depth(const char *name, GLint depth_bits, GLint stencil_bits)
{
    unsigned char *buffer = calloc((size_t)W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, stencil_bits, 0, NULL);
    GLint width = -1, height = -1, bytes = -1;
    void *values = NULL;
    GLboolean ok;
    OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H);
    scene();
    glFinish();
    ok = OSMesaGetDepthBuffer(ctx, &width, &height, &bytes, &values);
    printf("%s depth buffer: %d %dx%d, %d bytes a value\n", name, ok, width, height, bytes);
    if (ok)
        write_raw(name, values, (size_t)width * height * bytes);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buffer);
}

/* What the queries answer, bound and not. */
static void queries(void)
{
    unsigned char *buffer = calloc((size_t)W * H, 4);
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_BGRA, NULL);
    GLint width = -1, height = -1, format = -1, value = -1;
    void *pixels = NULL;
    static const GLint names[] = {OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH, OSMESA_Y_UP};
    unsigned i;
    printf("color buffer before binding: %d\n", OSMesaGetColorBuffer(ctx, &width, &height, &format, &pixels));
    OSMesaGetIntegerv(OSMESA_WIDTH, &value);
    printf("width with no context current: %d\n", value);
    printf("current before: %d\n", OSMesaGetCurrentContext() == NULL);
    printf("zero width: %d\n", OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 0, H));
    printf("null buffer: %d\n", OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H));
    printf("made current: %d\n", OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));
    printf("current: %d\n", OSMesaGetCurrentContext() == ctx);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        value = -1;
        OSMesaGetIntegerv(names[i], &value);
        printf("integer %#x: %d\n", names[i], value);
    }
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &value);
    printf("max width at least 4096: %d\n", value >= 4096);
    printf("color buffer: %d ", OSMesaGetColorBuffer(ctx, &width, &height, &format, &pixels));
    printf("%dx%d format %#x, the buffer given: %d\n", width, height, format, pixels == buffer);
    printf("proc glClear: %d\n", OSMesaGetProcAddress("glClear") != NULL);
    printf("proc OSMesaMakeCurrent: %d\n", OSMesaGetProcAddress("OSMesaMakeCurrent") == (OSMESAproc)OSMesaMakeCurrent);
    printf("proc not a function: %d\n", OSMesaGetProcAddress("notAFunction") == NULL);
    printf("released: %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    printf("current after release: %d\n", OSMesaGetCurrentContext() == NULL);
    printf("bad format: %d\n", OSMesaCreateContext(0x1234, NULL) == NULL);
    printf("negative depth: %d\n", OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL) == NULL);
    OSMesaDestroyContext(ctx);
    free(buffer);
}

int main(int argc, char **argv)
{
    unsigned i;
    if (argc != 2) {
        fprintf(stderr, "usage: osmesa_formats DIR\n");
        return 2;
    }
    dir = argv[1];
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
        one_format(&cases[i]);
    layouts();
    depth("depth-24-8", 24, 8);
    depth("depth-16", 16, 0);
    depth("depth-32", 32, 0);
    depth("stencil-8", 0, 8);
    depth("depth-none", 0, 0);
    queries();
    return 0;
}
