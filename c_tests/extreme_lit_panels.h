/* Shared by extreme_lighting.c and extreme_normals.c: a grid of lit spheres, one per panel,
 * each with its own light, material and normal handling.
 *
 * A sphere is drawn as one GL_POINTS point at every pixel centre it covers, with the sphere's
 * normal at that point, so every pixel shows the lighting equation evaluated at exactly one
 * vertex: no interpolation, no rasterization rule involved. That makes an exact evaluation
 * easy: tests/extremes_exact.rs evaluates the equation in f64 for every pixel from the
 * parameters this program prints (one `panel` line each) and compares glint and softpipe
 * with it.
 *
 * Under a modelview z scale s the vertex z is the sphere's z divided by s (the scale makes it
 * the sphere's again), except for s = 0, which takes every z to 0.
 *
 * The light is set while the modelview is the identity, so its position and spot direction
 * are in eye coordinates; the projection maps eye x, y to window pixels. A positional light's
 * position is given relative to its sphere's centre (the printed one is absolute). */
#include <GL/glut.h>
#include <stdio.h>
#include <math.h>

#define PANEL_SIZE 64
#define SPHERE_RADIUS 30.0
#define PANEL_COLUMNS 4

struct panel {
    const char *name;
    GLfloat light_ambient[4], light_diffuse[4], light_specular[4], light_position[4];
    GLfloat spot_direction[3], spot_exponent, spot_cutoff;
    GLfloat attenuation[3]; /* constant, linear, quadratic */
    GLfloat mat_ambient[4], mat_diffuse[4], mat_specular[4], mat_emission[4], shininess;
    GLfloat model_ambient[4];
    GLfloat normal_scale; /* the normal given is the unit normal times this */
    int normalize;        /* GL_NORMALIZE on */
    GLfloat z_scale;      /* the modelview is glScalef(1, 1, z_scale) */
};

#define WHITE { 1, 1, 1, 1 }
#define BLACK { 0, 0, 0, 1 }
#define GREY(v) { v, v, v, 1 }

/* The panel every table entry starts from and changes a few fields of (C99 lets a later
 * designator override an earlier one): a white positional light up and left of the sphere's
 * centre, a blue material with a grey highlight. */
#define BASE_PANEL \
    .light_ambient = GREY(0.1f), .light_diffuse = GREY(0.8f), .light_specular = WHITE, \
    .light_position = { -20, 25, 60, 1 }, .spot_direction = { 0, 0, -1 }, \
    .spot_exponent = 0, .spot_cutoff = 180, .attenuation = { 1, 0, 0 }, \
    .mat_ambient = GREY(0.2f), .mat_diffuse = { 0.2f, 0.5f, 0.9f, 1 }, .mat_specular = GREY(0.8f), \
    .mat_emission = BLACK, .shininess = 30, .model_ambient = GREY(0.2f), \
    .normal_scale = 1, .normalize = 0, .z_scale = 1

static const struct panel *panels;
static int panel_count;

static void print_floats(const GLfloat *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        printf(" %.9g", v[i]);
}

/* The light position in eye coordinates for the sphere at (x0, y0). */
static void light_position(const struct panel *p, int x0, int y0, GLfloat out[4])
{
    int i;
    for (i = 0; i < 4; i++)
        out[i] = p->light_position[i];
    if (p->light_position[3] != 0.0f) {
        out[0] = (GLfloat)(x0 + PANEL_SIZE / 2.0 + p->light_position[0] / p->light_position[3]);
        out[1] = (GLfloat)(y0 + PANEL_SIZE / 2.0 + p->light_position[1] / p->light_position[3]);
        out[2] = p->light_position[2] / p->light_position[3];
        out[3] = 1.0f;
    }
}

/* One line per panel, fields in struct order: what the exact evaluation reads. */
static void print_panel(const struct panel *p, int x0, int y0)
{
    GLfloat position[4];
    light_position(p, x0, y0, position);
    printf("panel %s %d %d %d %.9g", p->name, x0, y0, PANEL_SIZE, SPHERE_RADIUS);
    print_floats(p->light_ambient, 4);
    print_floats(p->light_diffuse, 4);
    print_floats(p->light_specular, 4);
    print_floats(position, 4);
    print_floats(p->spot_direction, 3);
    print_floats(&p->spot_exponent, 1);
    print_floats(&p->spot_cutoff, 1);
    print_floats(p->attenuation, 3);
    print_floats(p->mat_ambient, 4);
    print_floats(p->mat_diffuse, 4);
    print_floats(p->mat_specular, 4);
    print_floats(p->mat_emission, 4);
    print_floats(&p->shininess, 1);
    print_floats(p->model_ambient, 4);
    print_floats(&p->normal_scale, 1);
    printf(" %d", p->normalize);
    print_floats(&p->z_scale, 1);
    printf("\n");
}

static void set_light_and_material(const struct panel *p, int x0, int y0)
{
    GLfloat position[4];
    light_position(p, x0, y0, position);
    glLightfv(GL_LIGHT0, GL_AMBIENT, p->light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, p->light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, p->light_specular);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, p->spot_direction);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, p->spot_exponent);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, p->spot_cutoff);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, p->attenuation[0]);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, p->attenuation[1]);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, p->attenuation[2]);
    glMaterialfv(GL_FRONT, GL_AMBIENT, p->mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, p->mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, p->mat_specular);
    glMaterialfv(GL_FRONT, GL_EMISSION, p->mat_emission);
    glMaterialf(GL_FRONT, GL_SHININESS, p->shininess);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, p->model_ambient);
}

/* The object z that the modelview's z scale takes to eye z (0 under a zero scale), so that
 * every sphere stays inside the view volume: a 1e30 scale meets 1e-30 coordinates. */
static double object_z(const struct panel *p, double eye_z)
{
    return p->z_scale != 0.0f ? eye_z / p->z_scale : eye_z;
}

/* The sphere of panel p with its lower left corner at window pixel (x0, y0). */
static void draw_sphere(const struct panel *p, int x0, int y0)
{
    double cx = x0 + PANEL_SIZE / 2.0, cy = y0 + PANEL_SIZE / 2.0, r = SPHERE_RADIUS;
    int i, j;
    glLoadIdentity();
    set_light_and_material(p, x0, y0);
    glScalef(1.0f, 1.0f, p->z_scale);
    if (p->normalize)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
    glBegin(GL_POINTS);
    for (j = 0; j < PANEL_SIZE; j++) {
        for (i = 0; i < PANEL_SIZE; i++) {
            double x = x0 + i + 0.5, y = y0 + j + 0.5;
            double dx = x - cx, dy = y - cy, h2 = r * r - dx * dx - dy * dy;
            double z;
            if (h2 <= 0.0)
                continue;
            z = sqrt(h2);
            glNormal3f((GLfloat)(dx / r * p->normal_scale), (GLfloat)(dy / r * p->normal_scale),
                       (GLfloat)(z / r * p->normal_scale));
            glVertex3f((GLfloat)x, (GLfloat)y, (GLfloat)object_z(p, z));
        }
    }
    glEnd();
}

static int window_width(void) { return PANEL_COLUMNS * PANEL_SIZE; }
static int window_height(void) { return (panel_count + PANEL_COLUMNS - 1) / PANEL_COLUMNS * PANEL_SIZE; }

static void panel_origin(int k, int *x0, int *y0)
{
    *x0 = k % PANEL_COLUMNS * PANEL_SIZE;
    *y0 = window_height() - (k / PANEL_COLUMNS + 1) * PANEL_SIZE;
}

static void display(void)
{
    int k, x0, y0;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (k = 0; k < panel_count; k++) {
        panel_origin(k, &x0, &y0);
        draw_sphere(&panels[k], x0, y0);
    }
    glutSwapBuffers();
}

static void print_panels(void)
{
    int k, x0, y0;
    printf("window %d %d\n", window_width(), window_height());
    for (k = 0; k < panel_count; k++) {
        panel_origin(k, &x0, &y0);
        print_panel(&panels[k], x0, y0);
    }
    fflush(stdout);
}

static int run_panels(int argc, char **argv, const struct panel *list, int count, const char *title)
{
    panels = list;
    panel_count = count;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(window_width(), window_height());
    glutCreateWindow(title);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, window_width(), 0, window_height(), -1000, 1000);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    print_panels();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}

