// preprocessor: object-like and function-like #define, #ifdef/#ifndef/#else/#endif, #if with an expression, #elif, #undef, line continuation
#define GAIN 2
#define SQUARE(x) ((x) * (x))
#define LERP(a, b, k) \
    ((a) * (1 - (k)) + (b) * (k))
#ifndef USE_FANCY
#define SHADE(c) (c)
#else
#define SHADE(c) ((c) * 0.5)
#endif
#if GAIN > 1
#define BOOST 1
#endif
#if GAIN > 5
#define OFFSET undeclared_if_taken
#elif GAIN == 2
#define OFFSET 0.25
#else
#define OFFSET also_undeclared
#endif

surface preproc()
{
#ifdef BOOST
    float k = SQUARE(s) * GAIN;
#else
    float k = s;
#endif
#undef GAIN
#ifdef GAIN
    k = 0;
#endif
    Oi = Os;
    Ci = SHADE(Cs * LERP(0, 1, k)) + OFFSET;
}
