/* shadowspot: the spotlight with a shadow map. Inside the cone the light
   falls off with the inverse square of distance and with
   cos(angle off the axis)^beamdistribution, fading across the outer
   conedeltaangle; the shadow map named by shadowname (made by MakeShadow
   from a "zfile" render seen from the light) removes the fraction of the
   light that it finds in shadow. samples, blur, width and bias are passed
   to shadow(). With no shadowname it is the spotlight. */
light shadowspot(float intensity = 1;
                 color lightcolor = 1;
                 point from = point "shader" (0, 0, 0);
                 point to = point "shader" (0, 0, 1);
                 float coneangle = radians(30);
                 float conedeltaangle = radians(5);
                 float beamdistribution = 2;
                 string shadowname = "";
                 float samples = 16;
                 float blur = 0;
                 float width = 1;
                 float bias = 0.01;)
{
    uniform vector axis = normalize(to - from);
    uniform float outer = cos(coneangle);
    uniform float inner = cos(coneangle - conedeltaangle);
    illuminate(from, axis, coneangle) {
        float cosangle = (L . axis) / length(L);
        float atten = pow(cosangle, beamdistribution) / (L . L);
        atten *= smoothstep(outer, inner, cosangle);
        if (shadowname != "")
            atten *= 1 - shadow(shadowname, Ps, "samples", samples, "blur", blur,
                                "width", width, "bias", bias);
        Cl = atten * intensity * lightcolor;
    }
}
