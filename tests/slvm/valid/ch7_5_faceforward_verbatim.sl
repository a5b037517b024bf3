// Section 7.5 "faceforward expressed in Shading Language", verbatim: user functions named like a built-in hide it (both forms), extern of a global
vector faceforward (vector N, I, Nref)
{
    return (I.Nref > 0) ? -N : N;
}

vector faceforward (vector N, I)
{
    extern normal Ng;
    return faceforward (N, I, Ng);
}

surface ffverbatim()
{
    vector Nf = faceforward(vector normalize(N), I);
    vector Nr = faceforward(vector normalize(N), I, vector Ng);
    Oi = Os;
    Ci = Cs * (Nf . Nr);
}
