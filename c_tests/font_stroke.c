/* font_stroke: GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN with glutStrokeCharacter and
 * glutStrokeString (with newlines), scaled, rotated and at glLineWidth 2, laid out and boxed
 * with glutStrokeWidth, glutStrokeLength and glutStrokeHeight. */
#include <GL/glut.h>

static void box(float w, float h)
{
    glBegin(GL_LINE_LOOP);
    glVertex2f(0, 0);
    glVertex2f(w, 0);
    glVertex2f(w, h);
    glVertex2f(0, h);
    glEnd();
}

static void characters(void *font, int first, int last)
{
    int c;
    for (c = first; c <= last; c++)
        glutStrokeCharacter(font, c);
}

static void display(void)
{
    const unsigned char *hello = (const unsigned char *)"Hello, strokes!";
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();

    /* the printable range in both fonts, small */
    glColor3f(0.6f, 1, 0.6f);
    glPushMatrix();
    glTranslatef(5, 440, 0);
    glScalef(0.12f, 0.12f, 1);
    characters(GLUT_STROKE_ROMAN, 32, 79);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(5, 420, 0);
    glScalef(0.12f, 0.12f, 1);
    characters(GLUT_STROKE_ROMAN, 80, 126);
    glPopMatrix();
    glColor3f(0.6f, 0.8f, 1);
    glPushMatrix();
    glTranslatef(5, 395, 0);
    glScalef(0.1f, 0.1f, 1);
    characters(GLUT_STROKE_MONO_ROMAN, 32, 89);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(5, 378, 0);
    glScalef(0.1f, 0.1f, 1);
    characters(GLUT_STROKE_MONO_ROMAN, 90, 126);
    glPopMatrix();

    /* a string boxed by its measured length and the font height */
    glColor3f(1, 1, 0);
    glPushMatrix();
    glTranslatef(20, 300, 0);
    glScalef(0.3f, 0.3f, 1);
    glutStrokeString(GLUT_STROKE_ROMAN, hello);
    glPopMatrix();
    glColor3f(1, 0.3f, 0.3f);
    glPushMatrix();
    glTranslatef(20, 300, 0);
    glScalef(0.3f, 0.3f, 1);
    box(glutStrokeLengthf(GLUT_STROKE_ROMAN, hello), glutStrokeHeight(GLUT_STROKE_ROMAN));
    glTranslatef(0, -30, 0);
    box((float)glutStrokeLength(GLUT_STROKE_ROMAN, hello), 10);
    glTranslatef(0, -20, 0);
    box((float)glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'M') * 3, 10);
    glPopMatrix();

    /* thick, rotated, multi-line */
    glLineWidth(2);
    glColor3f(1, 0.6f, 0.2f);
    glPushMatrix();
    glTranslatef(60, 120, 0);
    glRotatef(20, 0, 0, 1);
    glScalef(0.25f, 0.25f, 1);
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"Mono\nRoman\ntext");
    glPopMatrix();
    glLineWidth(1);
    glColor3f(0.8f, 0.5f, 1);
    glPushMatrix();
    glTranslatef(360, 200, 0);
    glScalef(0.5f, 0.8f, 1);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Big\ngy");
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(640, 460);
    glutCreateWindow("font_stroke");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
