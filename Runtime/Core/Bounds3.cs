namespace GPUAnimBaker
{
    /// <summary>Axis-aligned bounds of positions stored as interleaved xyz floats.</summary>
    internal struct Bounds3
    {
        public double MinX, MinY, MinZ, MaxX, MaxY, MaxZ;

        public static Bounds3 Empty => new Bounds3
        {
            MinX = double.PositiveInfinity, MinY = double.PositiveInfinity, MinZ = double.PositiveInfinity,
            MaxX = double.NegativeInfinity, MaxY = double.NegativeInfinity, MaxZ = double.NegativeInfinity
        };

        public bool IsEmpty => MinX > MaxX;

        /// <summary>Grows the bounds to hold every position of <paramref name="xyz"/> (length 3n).</summary>
        public void Encapsulate(float[] xyz)
        {
            for (var i = 0; i + 2 < xyz.Length; i += 3)
            {
                double x = xyz[i], y = xyz[i + 1], z = xyz[i + 2];
                if (x < MinX) MinX = x;
                if (x > MaxX) MaxX = x;
                if (y < MinY) MinY = y;
                if (y > MaxY) MaxY = y;
                if (z < MinZ) MinZ = z;
                if (z > MaxZ) MaxZ = z;
            }
        }

        public double Min(int axis) => axis == 0 ? MinX : axis == 1 ? MinY : MinZ;

        public double Max(int axis) => axis == 0 ? MaxX : axis == 1 ? MaxY : MaxZ;

        public double Size(int axis) => Max(axis) - Min(axis);
    }
}
