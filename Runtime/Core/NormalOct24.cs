using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// A unit normal in one RGB24 texel: the octahedral map (Meyer et al. 2010; Cigolle et al. 2014) with
    /// 12 bits for each of its two coordinates, the physical limit of 24 bits. Encoding picks, of the four
    /// grid points around the exact one, the one whose decoded normal is closest ("precise" octahedral),
    /// which brings the worst angle error over the sphere from 0.0589 degrees (rounding) to 0.0395 (measured
    /// over two million directions by Tools~/python/tests/test_normals.py).
    /// <para>
    /// Texel layout, u and v the two 12-bit codes (0 .. 4095 for -1 .. 1):
    /// R = u &gt;&gt; 4, G = (u &amp; 15) &lt;&lt; 4 | v &gt;&gt; 8, B = v &amp; 255.
    /// The packed bits do not filter: the maps are point-sampled and decoded normals are blended.
    /// </para>
    /// </summary>
    internal static class NormalOct24
    {
        /// <summary>The largest code of each coordinate.</summary>
        public const int MaxCode = 4095;

        /// <summary>The bound the bake and the checker hold decoded normals to, in degrees.</summary>
        public const double BoundDegrees = 0.0586;

        /// <summary>Writes the texel of (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>) at
        /// <paramref name="at"/>; a zero or non-finite vector is written as +z (the bake refuses those before).</summary>
        public static void Encode(double x, double y, double z, byte[] texels, int at)
        {
            int u, v;
            Codes(x, y, z, out u, out v);
            texels[at] = (byte)(u >> 4);
            texels[at + 1] = (byte)(((u & 15) << 4) | (v >> 8));
            texels[at + 2] = (byte)(v & 255);
        }

        /// <summary>The unit normal of a texel.</summary>
        public static void Decode(byte r, byte g, byte b, out double x, out double y, out double z)
        {
            var u = (r << 4) | (g >> 4);
            var v = ((g & 15) << 8) | b;
            FromOctahedron(u * 2.0 / MaxCode - 1.0, v * 2.0 / MaxCode - 1.0, out x, out y, out z);
        }

        /// <summary>The two 12-bit codes of a normal: the best of the four grid points around it.</summary>
        public static void Codes(double x, double y, double z, out int u, out int v)
        {
            var length = Math.Sqrt(x * x + y * y + z * z);
            if (!(length > 0.0) || double.IsInfinity(length))
            {
                x = 0.0;
                y = 0.0;
                z = 1.0;
                length = 1.0;
            }
            x /= length;
            y /= length;
            z /= length;
            double ou, ov;
            ToOctahedron(x, y, z, out ou, out ov);
            var fu = (int)Math.Floor((ou * 0.5 + 0.5) * MaxCode);
            var fv = (int)Math.Floor((ov * 0.5 + 0.5) * MaxCode);
            u = 0;
            v = 0;
            var best = double.NegativeInfinity;
            for (var du = 0; du <= 1; du++)
                for (var dv = 0; dv <= 1; dv++)
                {
                    var cu = Math.Min(Math.Max(fu + du, 0), MaxCode);
                    var cv = Math.Min(Math.Max(fv + dv, 0), MaxCode);
                    double dx, dy, dz;
                    FromOctahedron(cu * 2.0 / MaxCode - 1.0, cv * 2.0 / MaxCode - 1.0, out dx, out dy, out dz);
                    var cosine = dx * x + dy * y + dz * z;
                    if (cosine > best)
                    {
                        best = cosine;
                        u = cu;
                        v = cv;
                    }
                }
        }

        /// <summary>The octahedral coordinates (-1 .. 1) of a unit vector; the lower half folds over the diagonals.</summary>
        public static void ToOctahedron(double x, double y, double z, out double u, out double v)
        {
            var sum = Math.Abs(x) + Math.Abs(y) + Math.Abs(z);
            u = x / sum;
            v = y / sum;
            if (z < 0.0)
            {
                var fu = (1.0 - Math.Abs(v)) * (u >= 0.0 ? 1.0 : -1.0);
                var fv = (1.0 - Math.Abs(u)) * (v >= 0.0 ? 1.0 : -1.0);
                u = fu;
                v = fv;
            }
        }

        /// <summary>The unit vector of octahedral coordinates (-1 .. 1).</summary>
        public static void FromOctahedron(double u, double v, out double x, out double y, out double z)
        {
            z = 1.0 - Math.Abs(u) - Math.Abs(v);
            var fold = Math.Max(-z, 0.0);
            x = u + (u >= 0.0 ? -fold : fold);
            y = v + (v >= 0.0 ? -fold : fold);
            var length = Math.Sqrt(x * x + y * y + z * z);
            x /= length;
            y /= length;
            z /= length;
        }
    }
}
