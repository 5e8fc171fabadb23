using System.Runtime.InteropServices;

namespace GPUAnimBaker
{
    /// <summary>IEEE 754 binary16 conversion, round to nearest even (what GPUs and numpy do).</summary>
    internal static class HalfFloat
    {
        /// <summary>Largest finite half float.</summary>
        public const float MaxValue = 65504f;

        [StructLayout(LayoutKind.Explicit)]
        struct FloatBits
        {
            [FieldOffset(0)] public float Float;
            [FieldOffset(0)] public uint Bits;
        }

        public static ushort FromFloat(float value)
        {
            var x = new FloatBits { Float = value }.Bits;
            var sign = (x >> 16) & 0x8000u;
            var mag = x & 0x7FFFFFFFu;
            if (mag >= 0x7F800000u) return (ushort)(sign | 0x7C00u | (mag > 0x7F800000u ? 0x200u : 0u));
            if (mag >= 0x477FF000u) return (ushort)(sign | 0x7C00u); // rounds past 65504
            if (mag < 0x38800000u)
            {
                // Subnormal half: value / 2^-24, rounded.
                if (mag <= 0x33000000u) return (ushort)sign;
                var exponent = (int)(mag >> 23);
                var mantissa = (mag & 0x7FFFFFu) | 0x800000u;
                var shift = 126 - exponent;
                var sub = mantissa >> shift;
                var rest = mantissa & ((1u << shift) - 1u);
                var halfway = 1u << (shift - 1);
                if (rest > halfway || (rest == halfway && (sub & 1u) != 0u)) sub++;
                return (ushort)(sign | sub);
            }
            var h = (mag - 0x38000000u) >> 13;
            var low = mag & 0x1FFFu;
            if (low > 0x1000u || (low == 0x1000u && (h & 1u) != 0u)) h++;
            return (ushort)(sign | h);
        }

        public static float ToFloat(ushort half)
        {
            var sign = (uint)(half & 0x8000) << 16;
            var exponent = (half >> 10) & 0x1F;
            var mantissa = (uint)(half & 0x3FF);
            uint bits;
            if (exponent == 0x1F) bits = sign | 0x7F800000u | (mantissa << 13);
            else if (exponent != 0) bits = sign | ((uint)(exponent + 112) << 23) | (mantissa << 13);
            else if (mantissa == 0) bits = sign;
            else
            {
                // Subnormal: normalise into a float.
                var e = 113;
                while ((mantissa & 0x400u) == 0) { mantissa <<= 1; e--; }
                bits = sign | ((uint)e << 23) | ((mantissa & 0x3FFu) << 13);
            }
            return new FloatBits { Bits = bits }.Float;
        }
    }
}
