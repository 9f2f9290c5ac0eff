/* Run by tests/cli.rs under `glint run`: reports which objects the process loaded for GL, GLU
   and GLUT, and exits with the status it is asked for. Built both against the system headers
   and libraries (plain gcc) and with `glint cc`. */
#define _GNU_SOURCE
#include <GL/glut.h>
#include <dlfcn.h>
#include <link.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

static int print_object(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    (void)data;
    if (info->dlpi_name && info->dlpi_name[0])
        printf("loaded %s\n", info->dlpi_name);
    return 0;
}

static void print_home(const char *what, void *address)
{
    Dl_info info;
    if (dladdr(address, &info) && info.dli_fname)
        printf("%s from %s\n", what, info.dli_fname);
    else
        printf("%s from nowhere\n", what);
}

int main(int argc, char **argv)
{
    GLUquadric *quadric;
    glutInit(&argc, argv);
    quadric = gluNewQuadric(); /* makes libGLU (which NEEDs libOpenGL.so.0) do real work */
    gluDeleteQuadric(quadric);
    print_home("glBegin", (void *)glBegin);
    print_home("glutInit", (void *)glutInit);
    print_home("glutBitmap9By15", GLUT_BITMAP_9_BY_15);
    printf("font handle is the global symbol: %s\n",
           dlsym(RTLD_DEFAULT, "glutBitmap9By15") == GLUT_BITMAP_9_BY_15 ? "yes" : "no");
    dl_iterate_phdr(print_object, NULL);
    fflush(stdout);
    if (argc > 1 && strcmp(argv[1], "signal") == 0)
        raise(SIGTERM);
    return argc > 1 ? atoi(argv[1]) : 0;
}
