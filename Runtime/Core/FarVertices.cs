using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>A coordinate the far-vertex rule refuses: where it is, and how far.</summary>
    internal struct FarVertex
    {
        public int Frame, Vertex, Axis;
        public float Value;

        /// <summary>The middle of the clip's coordinates on that axis, and the clip's size.</summary>
        public double Middle, Size;

        /// <summary>How many sizes the coordinate is from the middle.</summary>
        public double Sizes => Math.Abs(Value - Middle) / Size;

        public string AxisName => "xyz".Substring(Axis, 1);
    }

    /// <summary>
    /// The far-vertex rule of Documentation~/bundle-format.md ("Far vertices"): per clip, per axis,
    /// the quartiles Q1 and Q3 of every coordinate of every frame (0-based ranks floor((n-1)/4) and
    /// floor(3(n-1)/4)); the middle is (Q1+Q3)/2 and the clip's size S the largest Q3-Q1. A
    /// coordinate more than <see cref="Limit"/> × S from its middle is far: one such vertex stretches
    /// the bounds, and so the quantization step, of every other vertex. gpuanim-check applies the
    /// same rule to the reference frames, in its own implementation.
    /// </summary>
    internal static class FarVertices
    {
        /// <summary>How many sizes from the middle a coordinate may be. Real models stay within 1.6.</summary>
        public const double Limit = 100.0;

        /// <summary>The first far coordinate of a clip, in frame, vertex and axis order; false when there is none.</summary>
        public static bool TryFind(IList<float[]> frames, out FarVertex far)
        {
            far = default(FarVertex);
            var count = 0;
            foreach (var frame in frames) count += frame.Length / 3;
            if (count == 0) return false;
            var middle = new double[3];
            double size = 0;
            var values = new float[count];
            for (var axis = 0; axis < 3; axis++)
            {
                var n = 0;
                foreach (var frame in frames)
                    for (var i = axis; i < frame.Length; i += 3)
                        values[n++] = frame[i];
                var low = (count - 1) / 4;
                var high = (int)(3L * (count - 1) / 4);
                var q1 = Select(values, 0, count - 1, low);
                var q3 = Select(values, low, count - 1, high);
                middle[axis] = ((double)q1 + q3) / 2.0;
                size = Math.Max(size, (double)q3 - q1);
            }
            if (!(size > 0)) return false;
            var limit = Limit * size;
            for (var f = 0; f < frames.Count; f++)
            {
                var frame = frames[f];
                for (var i = 0; i < frame.Length; i++)
                {
                    if (!(Math.Abs(frame[i] - middle[i % 3]) > limit)) continue;
                    far = new FarVertex { Frame = f, Vertex = i / 3, Axis = i % 3, Value = frame[i], Middle = middle[i % 3], Size = size };
                    return true;
                }
            }
            return false;
        }

        /// <summary>
        /// The value of rank <paramref name="k"/> among values[left..right] (Hoare's quickselect);
        /// partially reorders that range so that ranks above k stay above it.
        /// </summary>
        static float Select(float[] values, int left, int right, int k)
        {
            while (left < right)
            {
                var pivot = MedianOfThree(values[left], values[left + (right - left) / 2], values[right]);
                int i = left, j = right;
                while (i <= j)
                {
                    while (values[i] < pivot) i++;
                    while (values[j] > pivot) j--;
                    if (i > j) break;
                    var t = values[i];
                    values[i] = values[j];
                    values[j] = t;
                    i++;
                    j--;
                }
                if (k <= j) right = j;
                else if (k >= i) left = i;
                else return values[k];
            }
            return values[k];
        }

        static float MedianOfThree(float a, float b, float c) =>
            Math.Max(Math.Min(a, b), Math.Min(Math.Max(a, b), c));
    }
}
