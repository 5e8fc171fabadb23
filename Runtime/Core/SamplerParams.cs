using System;

namespace GPUAnimBaker
{
    /// <summary>
    /// The remap between stored 0..1 values and model units: position = stored * scale + offset,
    /// per axis. The material gets it as <c>_SamplerParams</c> (offset xyz, scale w) and, for
    /// per-axis modes, <c>_SamplerScale</c> (scale xyz).
    /// </summary>
    public readonly struct SamplerParams
    {
        public readonly float OffsetX, OffsetY, OffsetZ;
        public readonly float ScaleX, ScaleY, ScaleZ;

        public SamplerParams(float offsetX, float offsetY, float offsetZ, float scaleX, float scaleY, float scaleZ)
        {
            OffsetX = offsetX; OffsetY = offsetY; OffsetZ = offsetZ;
            ScaleX = scaleX; ScaleY = scaleY; ScaleZ = scaleZ;
        }

        public static SamplerParams Identity => new SamplerParams(0f, 0f, 0f, 1f, 1f, 1f);

        public float Offset(int axis) => axis == 0 ? OffsetX : axis == 1 ? OffsetY : OffsetZ;

        public float Scale(int axis) => axis == 0 ? ScaleX : axis == 1 ? ScaleY : ScaleZ;

        /// <summary>
        /// Uniform mode (the seed's): one scale, the largest extent, and an offset that centres
        /// the bounds in 0..1. A model that never moves gets scale 0 and decodes to its centre.
        /// </summary>
        internal static SamplerParams Uniform(Bounds3 bounds)
        {
            RequireBounds(bounds);
            var s = Math.Max(bounds.Size(0), Math.Max(bounds.Size(1), bounds.Size(2)));
            var scale = (float)s;
            return new SamplerParams(
                (float)((bounds.MinX + bounds.MaxX) * 0.5 - 0.5 * s),
                (float)((bounds.MinY + bounds.MaxY) * 0.5 - 0.5 * s),
                (float)((bounds.MinZ + bounds.MaxZ) * 0.5 - 0.5 * s),
                scale, scale, scale);
        }

        /// <summary>Per-axis mode: offset = min, scale = extent on each axis (0 on a flat axis).</summary>
        internal static SamplerParams PerAxis(Bounds3 bounds)
        {
            RequireBounds(bounds);
            return new SamplerParams(
                (float)bounds.MinX, (float)bounds.MinY, (float)bounds.MinZ,
                (float)bounds.Size(0), (float)bounds.Size(1), (float)bounds.Size(2));
        }

        /// <summary>The params a precision mode uses for these bounds.</summary>
        internal static SamplerParams For(Precision precision, Bounds3 bounds)
        {
            switch (precision)
            {
                case Precision.Rgb24: return Uniform(bounds);
                case Precision.Rgb24Axis:
                case Precision.Rgb24x2: return PerAxis(bounds);
                default: return Identity;
            }
        }

        /// <summary>Stored value in 0..1 for coordinate <paramref name="value"/> on an axis; 0 where the scale is 0.</summary>
        public double ToStored(int axis, double value)
        {
            var scale = Scale(axis);
            if (scale <= 0f) return 0.0;
            var t = (value - Offset(axis)) / scale;
            return t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
        }

        /// <summary>Coordinate for a stored value in 0..1.</summary>
        public double FromStored(int axis, double stored) => stored * Scale(axis) + Offset(axis);

        /// <summary><c>_SamplerParams</c>: offset xyz, and the uniform scale in w (1 in per-axis modes).</summary>
        public void ToShaderParams(Precision precision, out float x, out float y, out float z, out float w)
        {
            x = OffsetX; y = OffsetY; z = OffsetZ;
            w = precision == Precision.Rgb24 ? ScaleX : 1f;
        }

        static void RequireBounds(Bounds3 bounds)
        {
            if (bounds.IsEmpty) throw new BakeException("no positions to bound: the clips hold no frames");
        }
    }
}
