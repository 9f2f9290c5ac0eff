/* Reads function names, one a line, and prints for each what the four GetProcAddress calls
 * of libGL/libglut/libOSMesa give for it, compared with the symbol the dynamic linker finds:
 *     NAME glX=same glXARB=same osmesa=same glut=same
 * where each is `same` (the exported function), `null`, or `other` (an address that is not
 * the exported symbol). The caller decides which answer each name must get. Declared here
 * rather than through glx.h, osmesa.h and glut.h, so that only the symbols are under test. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef void (*proc)(void);
extern proc glXGetProcAddress(const unsigned char *name);
extern proc glXGetProcAddressARB(const unsigned char *name);
extern void *OSMesaGetProcAddress(const char *name);
extern proc glutGetProcAddress(const char *name);

static const char *verdict(void *found, void *exported)
{
    if (!found)
        return "null";
    return found == exported ? "same" : "other";
}

int main(void)
{
    char name[256];
    while (fgets(name, sizeof name, stdin)) {
        name[strcspn(name, "\n")] = '\0';
        void *exported = dlsym(RTLD_DEFAULT, name);
        const unsigned char *glx_name = (const unsigned char *)name;
        printf("%s glX=%s glXARB=%s osmesa=%s glut=%s\n", name,
               verdict((void *)glXGetProcAddress(glx_name), exported),
               verdict((void *)glXGetProcAddressARB(glx_name), exported),
               verdict(OSMesaGetProcAddress(name), exported),
               verdict((void *)glutGetProcAddress(name), exported));
    }
    /* NULL is a name no table has. */
    printf("(null) glX=%s osmesa=%s glut=%s\n", verdict((void *)glXGetProcAddress(NULL), NULL),
           verdict(OSMesaGetProcAddress(NULL), NULL), verdict((void *)glutGetProcAddress(NULL), NULL));
    return 0;
}
