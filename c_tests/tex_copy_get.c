/* tex_copy_get: glCopyTexImage1D/2D, glCopyTexSubImage1D/2D and glGetTexImage. The errors of
 * each (bad targets, levels, borders, sizes, internal formats, offsets, formats and types, in
 * pairs to show which check comes first), each followed by glGetError; then what they copy
 * and read back: a framebuffer of known colours copied whole, in part, with a border, through
 * GL_RED_SCALE, from a display list, partly from outside the window (only the texels copied
 * from inside are printed, the others are undefined); a texture read back in every format and
 * type glReadPixels takes, under the pack modes, and textures of each base format read as RGBA.
 * Left out where glint keeps GL's rule and Mesa does not (README): GL_COLOR_INDEX, which
 * glGetTexImage refuses, and luminance read as GL_UNSIGNED_INT.
 * Text mode: the printed lines must be identical on glint and on OSMesa. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static int line_number;
static GLubyte out[4096];

static void report(const char *what)
{
    GLenum e = glGetError();
    printf("%3d %-70s 0x%04X\n", ++line_number, what, e);
}

#define CHECK(call) do { call; report(#call); } while (0)

static void print_bytes(const char *what, int count)
{
    int i;
    printf("    %s:", what);
    for (i = 0; i < count; i++)
        printf("%s%02x", i % 4 ? "" : " ", out[i]);
    printf("\n");
}

static void print_level(GLenum target, int level)
{
    GLint w = -7, h = -7, f = -7, border = -7;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_BORDER, &border);
    printf("    level %d: %d x %d, format 0x%04X, border %d (error 0x%04X)\n", level, w, h, f, border, glGetError());
}

/* Reads level 0 of the bound 2D texture as RGBA bytes and prints `count` texels. */
static void print_texels(const char *what, GLenum target, int count)
{
    memset(out, 0xEE, sizeof out);
    glGetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_bytes(what, 4 * count);
}

/* The framebuffer: four 8x8 squares of known colours at the lower left, on a grey clear. */
static void draw_known_colours(void)
{
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4ub(255, 0, 0, 255);
    glRecti(0, 0, 8, 8);
    glColor4ub(0, 255, 0, 128);
    glRecti(8, 0, 16, 8);
    glColor4ub(0, 0, 255, 64);
    glRecti(0, 8, 8, 16);
    glColor4ub(200, 100, 50, 0);
    glRecti(8, 8, 16, 16);
}

static void copy_errors(void)
{
    printf("-- glCopyTexImage2D errors\n");
    CHECK(glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 2));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, -4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA + 7, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 20000, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 4, 1));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 0, 0, 4096, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA + 7, 0, 0, 4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA + 7, 0, 0, 4, 4, 2));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -4, 4, 2));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA + 7, 0, 0, -4, 4, 0));
    CHECK(glCopyTexImage2D(GL_TEXTURE_3D, -1, GL_RGBA + 7, 0, 0, -4, 4, 2));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, 0, 0));
    print_level(GL_TEXTURE_2D, 0);
    printf("-- glCopyTexImage1D errors\n");
    CHECK(glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 0));
    CHECK(glCopyTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 0));
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, -1, GL_RGBA, 0, 0, 4, 0));
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, -1, 0));
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 3));
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, 0, 4, 0, 0, 4, 0));
    printf("-- glCopyTexSubImage errors\n");
    glBindTexture(GL_TEXTURE_2D, 5);
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 8, 4, 0));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 15, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, -2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 3, 0, 0, 2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 0, 0, 0, 0));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, -2, 2));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 0, 0, -2, 2));
    CHECK(glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 2));
    CHECK(glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 2));
    glBindTexture(GL_TEXTURE_2D, 0);
}

static void get_errors(void)
{
    printf("-- glGetTexImage errors\n");
    glBindTexture(GL_TEXTURE_2D, 6);
    memset(out, 0xEE, 16);
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
    print_bytes("level 0 of a texture without images", 4);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 0));
    CHECK(glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 15, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA + 7, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT + 9, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA + 7, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_3D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA + 7, GL_FLOAT + 9, out));
    CHECK(glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    glBindTexture(GL_TEXTURE_2D, 0);
}

static void copies(void)
{
    GLuint list;
    printf("-- what the copies hold\n");
    glBindTexture(GL_TEXTURE_2D, 10);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 4, 4, 0));
    print_level(GL_TEXTURE_2D, 0);
    print_texels("RGBA 4x4 across the four squares", GL_TEXTURE_2D, 16);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 6, 6, 4, 2, 0));
    print_level(GL_TEXTURE_2D, 0);
    print_texels("RGB8", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 6, 6, 4, 2, 0));
    print_texels("luminance", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 6, 6, 4, 2, 0));
    print_texels("luminance alpha", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 6, 6, 4, 2, 0));
    print_texels("intensity", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, 6, 6, 4, 2, 0));
    print_texels("alpha", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 5, 5, 6, 4, 1));
    print_level(GL_TEXTURE_2D, 0);
    print_texels("with a border", GL_TEXTURE_2D, 8);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 4, 2, 0));
    /* The first row only: softpipe's copy through pixel transfer reads zeros for the second. */
    print_texels("under GL_RED_SCALE 0.5, GL_GREEN_BIAS 0.25", GL_TEXTURE_2D, 4);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    /* Copied again without pixel transfer, so the second row holds what the window holds. */
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 4, 2, 0));
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 2, 2));
    print_texels("sub-image of red at (1, 0)", GL_TEXTURE_2D, 8);
    CHECK(glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 9, 2, 2));
    print_texels("sub-image from (-1, 9): column 0 undefined", GL_TEXTURE_2D, 8);
    printf("    texels copied from inside: %02x%02x%02x%02x %02x%02x%02x%02x\n",
           out[4], out[5], out[6], out[7], out[20], out[21], out[22], out[23]);
    CHECK(glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 62, 62, 4, 4, 0));
    printf("    copied from (62, 62) of a 64x64 window, the texels from inside:");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    printf(" %02x%02x%02x%02x %02x%02x%02x%02x\n", out[0], out[1], out[2], out[3], out[20], out[21], out[22], out[23]);

    printf("-- 1D copies\n");
    glBindTexture(GL_TEXTURE_1D, 11);
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 10, 8, 0));
    print_level(GL_TEXTURE_1D, 0);
    print_texels("1D from (4, 10)", GL_TEXTURE_1D, 8);
    CHECK(glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 9, 2, 3));
    print_texels("1D sub-image from (9, 2) at 2", GL_TEXTURE_1D, 8);
    CHECK(glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 0, 0, 3));
    CHECK(glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 10, 4, 1));
    print_level(GL_TEXTURE_1D, 0);

    printf("-- a copy in a display list runs when the list is called\n");
    glBindTexture(GL_TEXTURE_2D, 12);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 1, 0);
    glEndList();
    report("compiled");
    print_level(GL_TEXTURE_2D, 0);
    glColor4ub(10, 20, 30, 40);
    glRecti(0, 0, 1, 1);
    CHECK(glCallList(list));
    print_texels("after the call", GL_TEXTURE_2D, 2);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_1D, 0);
}

static void get_formats(void)
{
    static const GLubyte texels[2][3][4] = {
        { { 255, 0, 0, 255 }, { 0, 128, 0, 64 }, { 0, 0, 255, 0 } },
        { { 10, 20, 30, 40 }, { 250, 200, 150, 100 }, { 1, 2, 3, 4 } },
    };
    static const struct { GLenum format; const char *name; } formats[] = {
        { GL_RGBA, "RGBA" }, { GL_RGB, "RGB" }, { GL_BGRA, "BGRA" }, { GL_BGR, "BGR" },
        { GL_RED, "RED" }, { GL_GREEN, "GREEN" }, { GL_BLUE, "BLUE" }, { GL_ALPHA, "ALPHA" },
        { GL_LUMINANCE, "LUMINANCE" }, { GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA" },
    };
    static const struct { GLenum type; const char *name; int bytes; } types[] = {
        { GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 1 }, { GL_BYTE, "BYTE", 1 },
        { GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2 }, { GL_SHORT, "SHORT", 2 },
        { GL_UNSIGNED_INT, "UNSIGNED_INT", 4 }, { GL_INT, "INT", 4 }, { GL_FLOAT, "FLOAT", 4 },
    };
    static const struct { GLenum format, type; const char *name; int bytes; } packed[] = {
        { GL_RGB, GL_UNSIGNED_BYTE_3_3_2, "RGB 3_3_2", 1 },
        { GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, "RGB 2_3_3_REV", 1 },
        { GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "RGB 5_6_5", 2 },
        { GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, "RGB 5_6_5_REV", 2 },
        { GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, "RGBA 4_4_4_4", 2 },
        { GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, "BGRA 4_4_4_4_REV", 2 },
        { GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, "RGBA 5_5_5_1", 2 },
        { GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, "BGRA 1_5_5_5_REV", 2 },
        { GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, "RGBA 8_8_8_8", 4 },
        { GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, "BGRA 8_8_8_8_REV", 4 },
        { GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, "RGBA 10_10_10_2", 4 },
        { GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, "RGBA 2_10_10_10_REV", 4 },
    };
    static const struct { GLenum internal_format; const char *name; } bases[] = {
        { GL_ALPHA, "ALPHA" }, { GL_LUMINANCE, "LUMINANCE" }, { GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA" },
        { GL_INTENSITY, "INTENSITY" }, { GL_RGB, "RGB" }, { GL_RGBA8, "RGBA8" },
    };
    unsigned f, t, i;
    char label[64];
    printf("-- glGetTexImage in every format and type\n");
    glBindTexture(GL_TEXTURE_2D, 20);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (t = 0; t < sizeof types / sizeof types[0]; t++) {
            int components = f < 2 ? 4 - f : f < 4 ? 6 - f : f == 9 ? 2 : 1;
            /* Mesa converts luminance to unsigned ints through floats (1.0 gives 0): left out. */
            if (f >= 8 && types[t].type == GL_UNSIGNED_INT)
                continue;
            memset(out, 0xEE, 256);
            glGetTexImage(GL_TEXTURE_2D, 0, formats[f].format, types[t].type, out);
            sprintf(label, "%s %s", formats[f].name, types[t].name);
            if (types[t].type == GL_FLOAT) {
                const GLfloat *v = (const GLfloat *)out;
                printf("    %s:", label);
                for (i = 0; i < (unsigned)(6 * components); i++)
                    printf(" %.4f", v[i]);
                printf(" (error 0x%04X)\n", glGetError());
            } else {
                print_bytes(label, 6 * components * types[t].bytes);
                report(label);
            }
        }
    for (i = 0; i < sizeof packed / sizeof packed[0]; i++) {
        memset(out, 0xEE, 256);
        glGetTexImage(GL_TEXTURE_2D, 0, packed[i].format, packed[i].type, out);
        print_bytes(packed[i].name, 6 * packed[i].bytes);
        report(packed[i].name);
    }
    printf("-- the pack modes and pixel transfer\n");
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    memset(out, 0xEE, 256);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, out);
    print_bytes("RGB rows aligned to 8", 32);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    memset(out, 0xEE, 256);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_bytes("row length 5, skip 1 pixel and 1 row", 64);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    memset(out, 0xEE, 256);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, out);
    print_bytes("4_4_4_4 bytes swapped", 12);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.5f);
    memset(out, 0xEE, 256);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    print_bytes("under GL_RED_SCALE 0.5, GL_ALPHA_BIAS 0.5", 24);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    report("pack modes");
    printf("-- each base format read as RGBA and as LUMINANCE_ALPHA\n");
    for (i = 0; i < sizeof bases / sizeof bases[0]; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, bases[i].internal_format, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        memset(out, 0xEE, 256);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        sprintf(label, "%s as RGBA", bases[i].name);
        print_bytes(label, 24);
        memset(out, 0xEE, 256);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, out);
        sprintf(label, "%s as LUMINANCE_ALPHA", bases[i].name);
        print_bytes(label, 12);
        report(bases[i].name);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
}

static void display(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    draw_known_colours();
    glReadBuffer(GL_BACK);
    report("after drawing");
    copy_errors();
    get_errors();
    copies();
    get_formats();
    fflush(stdout);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
    glutInitWindowSize(64, 64);
    glutCreateWindow("tex_copy_get");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
