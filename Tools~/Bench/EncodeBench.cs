using System;
using System.Diagnostics;
using System.Globalization;

namespace GPUAnimBaker.Bench
{
    /// <summary>
    /// Encode throughput of the core: vertex-frames per second for each precision mode, on
    /// synthetic frames (VERTICES x FRAMES, default 10000 x 256). Prints one line per mode:
    /// "precision vertex_frames seconds vertex_frames_per_second".
    /// </summary>
    static class EncodeBench
    {
        static bool Positive(string text, out int value) =>
            int.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out value) && value > 0;

        static int Main(string[] args)
        {
            int vertices = 10000, frames = 256;
            if (args.Length > 2 || (args.Length > 0 && !Positive(args[0], out vertices)) || (args.Length > 1 && !Positive(args[1], out frames)))
            {
                Console.Error.WriteLine("usage: gpuanim-bench-encode [VERTICES [FRAMES]]   (positive whole numbers; default 10000 256)");
                return 2;
            }
            var data = new float[frames][];
            for (var f = 0; f < frames; f++)
            {
                data[f] = new float[3 * vertices];
                for (var i = 0; i < data[f].Length; i++) data[f][i] = (float)Math.Sin(0.001 * i + 0.05 * f) * 50f;
            }
            var bounds = Bounds3.Empty;
            foreach (var frame in data) bounds.Encapsulate(frame);

            foreach (Precision precision in Enum.GetValues(typeof(Precision)))
            {
                var samplerParams = SamplerParams.For(precision, bounds);
                var plan = LayoutPlan.Create("Bench", precision, Layout.Atlas, vertices, LayoutPlan.DefaultMaxWidth, LayoutPlan.MaxTextureSize,
                    new[] { "Clip" }, new[] { frames });
                var encoder = new PositionEncoder(precision, samplerParams);
                var maps = encoder.CreateMaps(plan.Width, plan.Maps[0].Height);
                Encode(encoder, data, plan, maps); // warm-up (JIT)
                var best = double.MaxValue;
                for (var run = 0; run < 3; run++)
                {
                    var watch = Stopwatch.StartNew();
                    Encode(encoder, data, plan, maps);
                    best = Math.Min(best, watch.Elapsed.TotalSeconds);
                }
                var count = (double)vertices * frames;
                Console.WriteLine(string.Format(CultureInfo.InvariantCulture, "{0} {1} {2:0.000000} {3:0}",
                    precision.ToName(), count, best, count / best));
            }
            return 0;
        }

        static void Encode(PositionEncoder encoder, float[][] data, LayoutPlan plan, byte[][] maps)
        {
            for (var f = 0; f < data.Length; f++) encoder.EncodeFrame(data[f], f, plan.Clips[0], plan.Width, maps);
        }
    }
}
