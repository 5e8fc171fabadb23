using System;
using System.Collections.Generic;
using NUnit.Framework;

namespace GPUAnimBaker.Tests
{
    public class RootTrackTests
    {
        // ---- A synthetic travelling clip -------------------------------------------------------------
        // A body of 15 rings x 20 vertices (300) around the root, bending and swaying in time with the clip,
        // carried by a root that moves and turns: V(t) = p(t) + q(t) local(t).

        const int Rings = 15, Around = 20;

        delegate void RootAt(double t, out double x, out double y, out double z, out double[] q);

        sealed class Travel
        {
            public string Name;
            public double Length;
            public bool Loop;
            public int Frames;
            public RootAt Root;
            public Func<double, double> Bend;

            public double FrameTime(int i) => Loop ? i * Length / Frames : i * Length / (Frames - 1);

            public RootPose PoseAt(double t)
            {
                double x, y, z;
                double[] q;
                Root(t, out x, out y, out z, out q);
                return new RootPose(x, y, z, q[0], q[1], q[2], q[3]);
            }

            /// <summary>Travelling vertex positions at time t, in double.</summary>
            public double[] At(double t)
            {
                double x, y, z;
                double[] q;
                Root(t, out x, out y, out z, out q);
                var bend = Bend(t);
                var result = new double[3 * Rings * Around];
                for (var r = 0; r < Rings; r++)
                    for (var a = 0; a < Around; a++)
                    {
                        var h = -0.9 + 1.8 * r / (Rings - 1);
                        var angle = 2 * Math.PI * a / Around;
                        var radius = 0.25 - 0.1 * Math.Abs(h);
                        double lx = radius * Math.Cos(angle) + 0.08 * bend * h, ly = h, lz = radius * Math.Sin(angle) + 0.05 * bend * h * h;
                        double rx, ry, rz;
                        Rotate(q, lx, ly, lz, out rx, out ry, out rz);
                        var v = 3 * (r * Around + a);
                        result[v] = x + rx;
                        result[v + 1] = y + ry;
                        result[v + 2] = z + rz;
                    }
                return result;
            }

            public ClipFrames Clip()
            {
                var clip = new ClipFrames { Name = Name, Length = (float)Length, Loop = Loop };
                for (var i = 0; i < Frames; i++) clip.Positions.Add(ToFloat(At(FrameTime(i))));
                return clip;
            }

            public List<RootPose> Poses()
            {
                var poses = new List<RootPose>();
                for (var i = 0; i < Frames; i++) poses.Add(PoseAt(FrameTime(i)));
                return poses;
            }
        }

        static double[] Mul(double[] a, double[] b) => new[]
        {
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]
        };

        static double[] Axis(double ax, double ay, double az, double angle)
        {
            var s = Math.Sin(0.5 * angle);
            return new[] { ax * s, ay * s, az * s, Math.Cos(0.5 * angle) };
        }

        static void Rotate(double[] q, double x, double y, double z, out double ox, out double oy, out double oz)
        {
            // v + 2 w (u x v) + 2 u x (u x v)
            double ux = q[0], uy = q[1], uz = q[2], w = q[3];
            double cx = uy * z - uz * y, cy = uz * x - ux * z, cz = ux * y - uy * x;
            ox = x + 2 * (w * cx + uy * cz - uz * cy);
            oy = y + 2 * (w * cy + uz * cx - ux * cz);
            oz = z + 2 * (w * cz + ux * cy - uy * cx);
        }

        static float[] ToFloat(double[] xyz)
        {
            var result = new float[xyz.Length];
            for (var i = 0; i < xyz.Length; i++) result[i] = (float)xyz[i];
            return result;
        }

        /// <summary>A walk that curves: 1.4 m/s on a circle at 60 deg/s, bobbing, with a pitch and roll wobble. Loops; 1 s, 32 frames.</summary>
        static Travel CurvingWalk() => new Travel
        {
            Name = "walk-curve", Length = 1.0, Loop = true, Frames = 32,
            Bend = t => Math.Sin(2 * Math.PI * t),
            Root = (double t, out double x, out double y, out double z, out double[] q) =>
            {
                const double speed = 1.4, turnRate = Math.PI / 3, yaw0 = 0.35;
                var yaw = yaw0 + turnRate * t;
                // Pivot values exact in float32 (0.25, -0.125).
                x = 0.25 + speed / turnRate * (Math.Cos(yaw0) - Math.Cos(yaw));
                z = -0.125 + speed / turnRate * (Math.Sin(yaw) - Math.Sin(yaw0));
                y = 0.9 + 0.03 * Math.Sin(4 * Math.PI * t);
                q = Mul(Axis(0, 1, 0, yaw), Mul(Axis(1, 0, 0, 0.08 * Math.Sin(2 * Math.PI * t)), Axis(0, 0, 1, 0.05 * Math.Cos(2 * Math.PI * t))));
            }
        };

        /// <summary>A fall: drops 4.9 m in 1 s drifting forward, turning 90 deg and tumbling 60 deg forward. Once; 16 frames.</summary>
        static Travel Fall() => new Travel
        {
            Name = "fall", Length = 1.0, Loop = false, Frames = 16,
            Bend = t => Math.Sin(3 * Math.PI * t),
            Root = (double t, out double x, out double y, out double z, out double[] q) =>
            {
                x = -0.5 + 0.5 * t;
                y = 1.2 - 4.9 * t * t;
                z = 0.75 + 0.2 * t;
                q = Mul(Axis(0, 1, 0, -0.6 + Math.PI / 2 * t), Axis(1, 0, 0, Math.PI / 3 * t));
            }
        };

        // ---- The reference: the travelling clip as the frames hold it ---------------------------------
        // At a frame time (in any cycle) the truth is the travelling clip itself. Between frames it is the
        // root moved linearly between the two frames' placements, turning at a constant rate, carrying the
        // linear blend of the two frames' in-place poses: all computed here in double from the exact root,
        // independently of the track, so that only the track's storage and the player's maths are measured.

        sealed class Exact
        {
            public double PivotX, PivotZ;
            public double[] X, Y, Z, Yaw; // per frame, and at index Frames the root at the clip's length
            public List<double[]> InPlace = new List<double[]>();
            public bool Height;

            public RootTransform Motion(int i) => RootTransform.About(PivotX, PivotZ, X[i] - X[0], Height ? Y[i] - Y[0] : 0, Z[i] - Z[0], Yaw[i] - Yaw[0]);
        }

        static Exact ExactOf(Travel travel, bool height)
        {
            var e = new Exact { Height = height };
            var n = travel.Frames;
            e.X = new double[n + 1]; e.Y = new double[n + 1]; e.Z = new double[n + 1]; e.Yaw = new double[n + 1];
            for (var i = 0; i <= n; i++)
            {
                var t = i < n ? travel.FrameTime(i) : travel.Length;
                var pose = travel.PoseAt(t);
                e.X[i] = pose.X; e.Y[i] = pose.Y; e.Z[i] = pose.Z;
                // The twist about +Y, unwrapped along the frames.
                var raw = 2 * Math.Atan2(pose.Qy, pose.Qw);
                e.Yaw[i] = i == 0 ? raw : e.Yaw[i - 1] + Math.IEEERemainder(raw - e.Yaw[i - 1], 2 * Math.PI);
            }
            e.PivotX = e.X[0];
            e.PivotZ = e.Z[0];
            for (var i = 0; i <= n; i++)
            {
                var travelling = travel.At(i < n ? travel.FrameTime(i) : travel.Length);
                var back = e.Motion(i).Inverse();
                var local = new double[travelling.Length];
                for (var v = 0; v < travelling.Length; v += 3)
                    back.Apply(travelling[v], travelling[v + 1], travelling[v + 2], out local[v], out local[v + 1], out local[v + 2]);
                e.InPlace.Add(local);
            }
            return e;
        }

        /// <summary>The reference positions at clip time tau (within one cycle, frames i and i + 1, weight w), before k cycles.</summary>
        static double[] Reference(Travel travel, Exact e, int i, int next, double w, long k)
        {
            RootTransform root;
            double[] pose;
            Reference(travel, e, i, next, w, k, out root, out pose);
            return Moved(root, pose);
        }

        static double[] Moved(RootTransform root, double[] xyz)
        {
            var result = new double[xyz.Length];
            for (var v = 0; v < xyz.Length; v += 3) root.Apply(xyz[v], xyz[v + 1], xyz[v + 2], out result[v], out result[v + 1], out result[v + 2]);
            return result;
        }

        /// <summary>The exact root motion and the exact blended in-place pose that <see cref="Reference(Travel, Exact, int, int, double, long)"/> combines.</summary>
        static void Reference(Travel travel, Exact e, int i, int next, double w, long k, out RootTransform motion, out double[] pose)
        {
            // next == Frames: the cycle's end (a loop's root at its length, its pose that of frame 0).
            var j = next;
            var root = RootTransform.About(e.PivotX, e.PivotZ,
                Lerp(e.X[i], e.X[j], w) - e.X[0], e.Height ? Lerp(e.Y[i], e.Y[j], w) - e.Y[0] : 0, Lerp(e.Z[i], e.Z[j], w) - e.Z[0],
                Lerp(e.Yaw[i], e.Yaw[j], w) - e.Yaw[0]);
            if (k != 0) root = RootTransform.Compose(e.Motion(travel.Loop ? travel.Frames : travel.Frames - 1).Power(k), root);
            var a = e.InPlace[i];
            var b = e.InPlace[j];
            pose = new double[a.Length];
            for (var v = 0; v < a.Length; v++) pose[v] = Lerp(a[v], b[v], w);
            motion = root;
        }

        static double Lerp(double a, double b, double w) => a + (b - a) * w;

        /// <summary>What the player shows at a play time: the shader's blend of the in-place frames, moved by the track.</summary>
        static double[] Played(RootMotionBake bake, double playTime, AnimPlayMode mode)
        {
            var clip = bake.Clip;
            var track = bake.Track;
            int f0, f1;
            double w;
            ClipClock.FramesAt(ClipClock.ClipTime(playTime, clip.Length, mode), clip.Length, clip.Positions.Count, clip.Loop, out f0, out f1, out w);
            var root = track.At(playTime, mode);
            float[] a = clip.Positions[f0], b = clip.Positions[f1];
            var result = new double[a.Length];
            for (var v = 0; v < a.Length; v += 3)
                root.Apply(Lerp(a[v], b[v], w), Lerp(a[v + 1], b[v + 1], w), Lerp(a[v + 2], b[v + 2], w), out result[v], out result[v + 1], out result[v + 2]);
            return result;
        }

        static double Worst(double[] a, double[] b)
        {
            var worst = 0.0;
            for (var v = 0; v < a.Length; v += 3)
            {
                double dx = a[v] - b[v], dy = a[v + 1] - b[v + 1], dz = a[v + 2] - b[v + 2];
                worst = Math.Max(worst, Math.Sqrt(dx * dx + dy * dy + dz * dz));
            }
            return worst;
        }

        static double MaxAbs(IEnumerable<float[]> frames)
        {
            var m = 0.0;
            foreach (var f in frames) foreach (var x in f) m = Math.Max(m, Math.Abs((double)x));
            return m;
        }

        static double MaxAbs(double[] xyz)
        {
            var m = 0.0;
            foreach (var x in xyz) m = Math.Max(m, Math.Abs(x));
            return m;
        }

        sealed class Row
        {
            public string Clip, Mode, Samples;
            public long Cycles;
            public int Count;
            public double Error, Bound, Noise, Sampling, TrackAlone;
        }

        static readonly List<Row> Table = new List<Row>();

        /// <summary>
        /// Plays the in-place bake of <paramref name="travel"/> at every frame time and three times between
        /// frames, in <paramref name="mode"/>, over the given cycles, against the reference; adds rows to the table
        /// and asserts each error is within the stored track's bound plus float32 noise.
        /// </summary>
        static void Prove(Travel travel, bool height, AnimPlayMode mode, long[] cycles)
        {
            var clip = travel.Clip();
            var bake = RootMotionExtractor.Extract(clip, travel.Poses(), travel.Loop ? travel.PoseAt(travel.Length) : (RootPose?)null,
                RootMotion.InPlace, height);
            var exact = ExactOf(travel, height);
            Assert.AreEqual(exact.PivotX, bake.Track.PivotX, 0, "pivots exact in float32 by construction");
            Assert.AreEqual(exact.PivotZ, bake.Track.PivotZ, 0);
            var reach = bake.Track.Reach(bake.Clip.Positions);
            var n = travel.Frames;
            var step = travel.Loop ? travel.Length / n : travel.Length / (n - 1);
            var intervals = travel.Loop ? n : n - 1;
            // Samples (frame i, weight w) of one cycle; for a clip not sampled as a loop, its last frame too, and
            // for ping-pong a loop's end (its turning point). Ping-pong shows each twice, going and coming back.
            var samples = new List<KeyValuePair<int, double>>();
            for (var i = 0; i < intervals; i++)
                foreach (var w in new[] { 0.0, 0.25, 0.5, 0.8 }) samples.Add(new KeyValuePair<int, double>(i, w));
            if (!travel.Loop || mode == AnimPlayMode.PingPong) samples.Add(new KeyValuePair<int, double>(intervals, 0));
            foreach (var k in cycles)
            {
                var framesRow = new Row { Clip = travel.Name + (height ? " (+height)" : ""), Mode = mode.ToString(), Samples = "frames", Cycles = k };
                var betweenRow = new Row { Clip = framesRow.Clip, Mode = framesRow.Mode, Samples = "between", Cycles = k };
                var bound = bake.Track.StoredErrorBound(reach, k);
                foreach (var sample in samples)
                {
                    int i = sample.Key;
                    double w = sample.Value;
                    var clipTime = (i + w) * step;
                    var playTimes = mode == AnimPlayMode.PingPong ? new[] { clipTime, 2 * travel.Length - clipTime }
                        : mode == AnimPlayMode.Once && i == 0 && w == 0 ? new[] { 0.0, -0.3 }
                        : mode == AnimPlayMode.Once && i == intervals ? new[] { travel.Length, travel.Length + 0.4 }
                        : new[] { k * travel.Length + clipTime };
                    // At a frame: the travelling clip; between frames: the reference.
                    var truth = w == 0 ? travel.At(k * travel.Length + (i == intervals ? travel.Length : travel.FrameTime(i)))
                        : Reference(travel, exact, i, i + 1, w, k);
                    var continuous = travel.At(k * travel.Length + clipTime);
                    RootTransform exactMotion;
                    double[] exactPose;
                    Reference(travel, exact, i, i == intervals ? i : i + 1, w, k, out exactMotion, out exactPose);
                    foreach (var playTime in playTimes)
                    {
                        // The track alone, with no float32 vertices: the stored motion against the exact one, on the exact pose.
                        var alone = Worst(Moved(bake.Track.At(playTime, mode), exactPose), Moved(exactMotion, exactPose));
                        (w == 0 ? framesRow : betweenRow).TrackAlone = Math.Max((w == 0 ? framesRow : betweenRow).TrackAlone, alone);
                        Assert.LessOrEqual(alone, bound + 1e-12, $"{travel.Name} {mode} play time {playTime}: the track alone errs {alone:E3}, over its bound {bound:E3}");
                        var played = Played(bake, playTime, mode);
                        var error = Worst(played, truth);
                        // float32 noise: the travelling input and the in-place frames are float32 (half an ulp each).
                        var noise = Math.Sqrt(3) * Math.Pow(2, -24) * 1.01 * (MaxAbs(truth) + MaxAbs(bake.Clip.Positions)) + 1e-12;
                        var row = w == 0 ? framesRow : betweenRow;
                        row.Count++;
                        row.Error = Math.Max(row.Error, error);
                        row.Bound = bound;
                        row.Noise = Math.Max(row.Noise, noise);
                        if (w != 0) row.Sampling = Math.Max(row.Sampling, Worst(played, continuous));
                        Assert.LessOrEqual(error, bound + noise,
                            $"{travel.Name} {mode} play time {playTime}: error {error:E3} over bound {bound:E3} + noise {noise:E3}");
                    }
                }
                Table.Add(framesRow);
                if (betweenRow.Count > 0) Table.Add(betweenRow);
            }
        }

        [Test]
        public void InPlace_ReappliedByThePlayer_ReproducesTheTravellingClips()
        {
            Table.Clear();
            Prove(CurvingWalk(), false, AnimPlayMode.Loop, new long[] { 0, 1, 2, 5, -1 });
            Prove(CurvingWalk(), false, AnimPlayMode.PingPong, new long[] { 0 });
            Prove(Fall(), false, AnimPlayMode.Once, new long[] { 0 });
            Prove(Fall(), true, AnimPlayMode.Once, new long[] { 0 });
            Prove(Fall(), false, AnimPlayMode.PingPong, new long[] { 0 });
            Console.WriteLine("Root motion in place, re-applied by the player (metres; worst over 300 vertices and every time of the row):");
            Console.WriteLine($"{"clip",-18} {"play",-8} {"times",-8} {"cycles",6} {"n",4} {"error",10} {"track alone",12} {"track bound",12} {"f32 noise",10} {"vs continuous",14}");
            foreach (var r in Table)
                Console.WriteLine($"{r.Clip,-18} {r.Mode,-8} {r.Samples,-8} {r.Cycles,6} {r.Count,4} {r.Error,10:E2} {r.TrackAlone,12:E2} {r.Bound,12:E2} {r.Noise,10:E2} {(r.Samples == "between" ? r.Sampling.ToString("E2") : "-"),14}");
            Console.WriteLine("error: against the travelling clip at frame times, against the frames' root interpolated exactly between them;");
            Console.WriteLine("track alone: the stored track's motion against the exact one on the exact pose (asserted within the bound, no noise);");
            Console.WriteLine("track bound: RootTrack.StoredErrorBound (float32 storage); vs continuous: against the analytic clip between frames (sampling, not asserted).");
            foreach (var r in Table) Assert.LessOrEqual(r.Error, r.Bound + r.Noise, r.Clip + " " + r.Mode + " " + r.Samples + " " + r.Cycles);
            // The map's own decode bound (half a quantization step per axis, RGB24), in place and with the travel in the vertices.
            Console.WriteLine("map decode bound (half a step, Euclidean), which the in-place error adds to:");
            foreach (var travel in new[] { CurvingWalk(), Fall() })
            {
                var clip = travel.Clip();
                var inPlace = RootMotionExtractor.Extract(clip, travel.Poses(), travel.Loop ? travel.PoseAt(travel.Length) : (RootPose?)null).Clip;
                var height = RootMotionExtractor.Extract(clip, travel.Poses(), travel.Loop ? travel.PoseAt(travel.Length) : (RootPose?)null,
                    RootMotion.InPlace, true).Clip;
                foreach (var precision in new[] { Precision.Rgb24, Precision.Rgb24Axis })
                {
                    double baked = DecodeBound(clip, precision), placed = DecodeBound(inPlace, precision), placedHeight = DecodeBound(height, precision);
                    Console.WriteLine($"  {travel.Name,-12} {precision,-10} into vertices {baked:E2}   in place {placed:E2}   in place, height out {placedHeight:E2}");
                    Assert.LessOrEqual(placed, baked, travel.Name + ": in place, the map's step is no larger");
                    if (precision == Precision.Rgb24Axis) Assert.Less(placed, baked, travel.Name + ": in place, the horizontal steps are smaller");
                }
            }
        }

        static double DecodeBound(ClipFrames clip, Precision precision)
        {
            var bounds = Bounds3.Empty;
            foreach (var f in clip.Positions) bounds.Encapsulate(f);
            var p = SamplerParams.For(precision, bounds);
            var levels = precision.Levels();
            var sum = 0.0;
            for (var axis = 0; axis < 3; axis++) sum += Math.Pow(0.5 * p.Scale(axis) / levels, 2);
            return Math.Sqrt(sum);
        }

        [Test]
        public void InPlace_TakesOutTheTravelAndTurnAndKeepsTheHeight()
        {
            var travel = Fall();
            var bake = RootMotionExtractor.Extract(travel.Clip(), travel.Poses(), null);
            Assert.AreEqual(RootMotion.InPlace, bake.Mode);
            var last = bake.Track.Frames[15];
            Assert.AreEqual(0.5, last.X, 1e-6);
            Assert.AreEqual(0.0, last.Y, "height stays in the vertices by default");
            Assert.AreEqual(0.2, last.Z, 1e-6);
            Assert.AreEqual(Math.PI / 2, last.Yaw, 1e-6);
            Assert.AreEqual(last, bake.Track.Cycle, "a clip not sampled as a loop ends its cycle at its last frame");
            // The in-place root stays over frame 0's pivot: the body's centre ring moves by no more than its bend.
            var withHeight = RootMotionExtractor.Extract(travel.Clip(), travel.Poses(), null, RootMotion.InPlace, extractHeight: true);
            Assert.AreEqual(-4.9, withHeight.Track.Frames[15].Y, 1e-5);
            Assert.IsTrue(withHeight.Track.Height);
            var b = Bounds3.Empty;
            foreach (var f in withHeight.Clip.Positions) b.Encapsulate(f);
            var travelling = Bounds3.Empty;
            foreach (var f in travel.Clip().Positions) travelling.Encapsulate(f);
            Console.WriteLine($"fall: travelling bounds y {travelling.Size(1):F3} m, in place with height out {b.Size(1):F3} m");
            Assert.Less(b.Size(1), travelling.Size(1) / 2, "taking the height out shrinks the map's range");
        }

        [Test]
        public void ALoop_AccumulatesItsCycleAndTheBoundGrowsWithTheCycles()
        {
            var travel = CurvingWalk();
            var bake = RootMotionExtractor.Extract(travel.Clip(), travel.Poses(), travel.PoseAt(1.0));
            var track = bake.Track;
            Assert.AreEqual(Math.PI / 3, track.Cycle.Yaw, 1e-6, "60 degrees a cycle");
            var cycle = track.MotionOf(track.Cycle);
            for (var k = -2; k <= 6; k++)
            {
                var at = track.At(k + 0.3, AnimPlayMode.Loop);
                var expected = RootTransform.Compose(cycle.Power(k), track.Within(0.3));
                Assert.AreEqual(expected.X, at.X, 1e-9);
                Assert.AreEqual(expected.Z, at.Z, 1e-9);
                Assert.AreEqual(expected.Yaw, at.Yaw, 1e-9);
            }
            // Six cycles of 60 degrees come back to the start heading, on the same circle.
            var round = track.At(6.0, AnimPlayMode.Loop);
            Assert.AreEqual(2 * Math.PI, round.Yaw, 1e-5);
            Assert.AreEqual(0, round.X, 1e-5);
            Assert.AreEqual(0, round.Z, 1e-5);
            Assert.Less(track.StoredErrorBound(2), track.StoredErrorBound(2, 10));
            Assert.Less(track.StoredErrorBound(1), track.StoredErrorBound(2));
            // Between two player updates: the motion that takes the one to the other.
            var step = track.Between(0.9, 1.1, AnimPlayMode.Loop);
            var chained = RootTransform.Compose(step, track.At(0.9, AnimPlayMode.Loop));
            var direct = track.At(1.1, AnimPlayMode.Loop);
            Assert.AreEqual(direct.X, chained.X, 1e-9);
            Assert.AreEqual(direct.Z, chained.Z, 1e-9);
            Assert.AreEqual(direct.Yaw, chained.Yaw, 1e-9);
        }

        [Test]
        public void Once_ClampsAndPingPong_TurnsBackWithoutAccumulating()
        {
            var travel = Fall();
            var track = RootMotionExtractor.Extract(travel.Clip(), travel.Poses(), null).Track;
            Assert.AreEqual(0, track.At(-1, AnimPlayMode.Once).Yaw, 0);
            Assert.AreEqual(track.Frames[15].Yaw, track.At(7, AnimPlayMode.Once).Yaw, 1e-7);
            Assert.AreEqual(track.At(0.4, AnimPlayMode.PingPong).X, track.At(1.6, AnimPlayMode.PingPong).X, 1e-9);
            Assert.AreEqual(track.At(0.4, AnimPlayMode.PingPong).X, track.At(2.4, AnimPlayMode.PingPong).X, 1e-9);
            Assert.AreEqual(0, ClipClock.Cycles(5.5, 1, AnimPlayMode.PingPong));
            Assert.AreEqual(0, ClipClock.Cycles(5.5, 1, AnimPlayMode.Once));
            Assert.AreEqual(5, ClipClock.Cycles(5.5, 1, AnimPlayMode.Loop));
            Assert.AreEqual(-1, ClipClock.Cycles(-0.5, 1, AnimPlayMode.Loop));
        }

        [Test]
        public void ALoopAtItsLength_IsAtTheCycleEnd()
        {
            var travel = CurvingWalk();
            var track = RootMotionExtractor.Extract(travel.Clip(), travel.Poses(), travel.PoseAt(1.0)).Track;
            // Ping-pong turns at the length: the shader shows frame 0's pose, the root is a whole cycle on.
            var end = track.At(1.0, AnimPlayMode.PingPong);
            Assert.AreEqual(track.Cycle.Yaw, end.Yaw, 1e-7);
            // Just before the length, between the last frame and the cycle's end.
            var before = track.Within(1.0 - 0.5 / 32);
            Assert.AreEqual(0.5 * (track.Frames[31].Yaw + track.Cycle.Yaw), before.Yaw, 1e-6);
        }

        [Test]
        public void AClipWithoutRootMotion_IsUnchanged()
        {
            var travel = CurvingWalk();
            var clip = travel.Clip();
            var still = new List<RootPose>();
            for (var i = 0; i < clip.Positions.Count; i++) still.Add(RootPose.Turned(0.3, 1.0, -2.0, 0.7));
            var bake = RootMotionExtractor.Extract(clip, still, RootPose.Turned(0.3, 1.0, -2.0, 0.7));
            for (var i = 0; i < clip.Positions.Count; i++)
            {
                CollectionAssert.AreEqual(clip.Positions[i], bake.Clip.Positions[i], "frame " + i);
                Assert.AreEqual(new RootDelta(0, 0, 0, 0), bake.Track.Frames[i]);
            }
            Assert.AreEqual(new RootDelta(0, 0, 0, 0), bake.Track.Cycle);
            var at = bake.Track.At(3.7, AnimPlayMode.Loop);
            Assert.AreEqual(0, at.X, 1e-15);
            Assert.AreEqual(0, at.Z, 1e-15);
            Assert.AreEqual(0, at.Yaw, 0);
        }

        [Test]
        public void FrameZero_IsLeftAsItIs()
        {
            var travel = Fall();
            var clip = travel.Clip();
            var bake = RootMotionExtractor.Extract(clip, travel.Poses(), null);
            CollectionAssert.AreEqual(clip.Positions[0], bake.Clip.Positions[0]);
            Assert.AreNotSame(clip, bake.Clip, "the input clip is not changed");
        }

        [Test]
        public void Normals_TurnWithTheRoot()
        {
            var travel = Fall();
            var clip = travel.Clip();
            for (var i = 0; i < clip.Positions.Count; i++) clip.Normals.Add(new[] { 1f, 0.5f, 0f });
            var bake = RootMotionExtractor.Extract(clip, travel.Poses(), null);
            var yaw = bake.Track.Frames[15].Yaw;
            var n = bake.Clip.Normals[15];
            // Taken back by -yaw: (1, 0) -> (cos yaw, sin yaw) under R(-yaw).
            Assert.AreEqual(Math.Cos(yaw), n[0], 1e-6);
            Assert.AreEqual(0.5f, n[1]);
            Assert.AreEqual(Math.Sin(yaw), n[2], 1e-6);
        }

        [Test]
        public void BakedIn_LeavesThePositionsAndStoresNoTrack()
        {
            var travel = CurvingWalk();
            var clip = travel.Clip();
            var copy = new List<float[]>();
            foreach (var f in clip.Positions) copy.Add((float[])f.Clone());
            var bake = RootMotionExtractor.Extract(clip, travel.Poses(), null, RootMotion.BakedIn);
            Assert.AreEqual(RootMotion.BakedIn, bake.Mode);
            Assert.IsNull(bake.Track);
            Assert.AreSame(clip, bake.Clip);
            for (var i = 0; i < copy.Count; i++) CollectionAssert.AreEqual(copy[i], bake.Clip.Positions[i]);
            Assert.AreEqual(RootMotion.InPlace, default(RootMotion), "in place is the default");
        }

        static ClipFrames SmallClip(int frames, bool loop = false)
        {
            var clip = new ClipFrames { Name = "small", Length = 1f, Loop = loop };
            for (var i = 0; i < frames; i++) clip.Positions.Add(new[] { 0f, 1f, 2f, 3f, 4f, 5f });
            return clip;
        }

        static List<RootPose> Poses(int n, RootPose pose)
        {
            var list = new List<RootPose>();
            for (var i = 0; i < n; i++) list.Add(pose);
            return list;
        }

        static string Refused(ClipFrames clip, IList<RootPose> poses, RootPose? end = null)
        {
            var e = Assert.Throws<BakeException>(() => RootMotionExtractor.Extract(clip, poses, end));
            Assert.AreEqual("clip 'small'", e.Subject);
            return e.Message;
        }

        [Test]
        public void DegenerateInput_IsRefusedWithAMessage()
        {
            var ok = RootPose.Turned(0, 0, 0, 0);
            StringAssert.Contains("no frames", Refused(SmallClip(0), Poses(0, ok)));
            StringAssert.Contains("2 frames but 1 root poses", Refused(SmallClip(2), Poses(1, ok)));
            StringAssert.Contains("not a unit quaternion (length 2)", Refused(SmallClip(2), Poses(2, new RootPose(0, 0, 0, 0, 0, 0, 2))));
            StringAssert.Contains("not a unit quaternion (length 0)", Refused(SmallClip(2), Poses(2, new RootPose(0, 0, 0, 0, 0, 0, 0))));
            StringAssert.Contains("not finite", Refused(SmallClip(2), Poses(2, new RootPose(double.NaN, 0, 0, 0, 0, 0, 1))));
            StringAssert.Contains("not finite", Refused(SmallClip(2), Poses(2, new RootPose(0, 0, 0, 0, double.NaN, 0, 1))));
            StringAssert.Contains("upside down", Refused(SmallClip(2), Poses(2, new RootPose(0, 0, 0, 1, 0, 0, 0))));
            StringAssert.Contains("at the clip's length", Refused(SmallClip(2, loop: true), Poses(2, ok)));
            StringAssert.Contains("the cycle's end", Refused(SmallClip(2, loop: true), Poses(2, ok), new RootPose(0, 0, 0, 0, 0, 0, 3)));
            var nan = SmallClip(2);
            nan.Positions[1][4] = float.NaN;
            StringAssert.Contains("frame 1 vertex 1 is not finite", Refused(nan, Poses(2, ok)));
            var ragged = SmallClip(2);
            ragged.Positions[1] = new[] { 1f, 2f };
            StringAssert.Contains("same vertex count", Refused(ragged, Poses(2, ok)));
            var noLength = SmallClip(2);
            noLength.Length = 0f;
            StringAssert.Contains("length 0 s", Refused(noLength, Poses(2, ok)));
            Assert.Throws<ArgumentNullException>(() => RootMotionExtractor.Extract(null, Poses(2, ok), null));
            Assert.Throws<ArgumentNullException>(() => RootMotionExtractor.Extract(SmallClip(2), null, null));
            var track = RootMotionExtractor.Extract(SmallClip(2), Poses(2, ok), null).Track;
            Assert.Throws<ArgumentOutOfRangeException>(() => track.At(double.NaN, AnimPlayMode.Loop));
            Assert.Throws<ArgumentOutOfRangeException>(() => track.StoredErrorBound(double.NaN));
        }

        [Test]
        public void ANearlyUnitQuaternion_IsNormalized()
        {
            var q = 1 + 1e-5;
            var pose = new RootPose(0, 0, 0, 0, Math.Sin(0.25) * q, 0, Math.Cos(0.25) * q);
            Assert.AreEqual(0.5, RootMotionExtractor.YawOf(pose), 1e-12);
        }

        [Test]
        public void Yaw_IsTheTwistAboutUp_WhateverTheSwing()
        {
            var yaw = Axis(0, 1, 0, 2.5);
            var swing = Axis(Math.Sqrt(0.5), 0, Math.Sqrt(0.5), 0.7);
            foreach (var q in new[] { Mul(yaw, swing), Mul(swing, yaw) })
                Assert.AreEqual(2.5, RootMotionExtractor.YawOf(new RootPose(0, 0, 0, q[0], q[1], q[2], q[3])), 1e-12);
            // Past a half turn, the yaw wraps to (-pi, pi]; along a track it is unwrapped.
            Assert.AreEqual(3.5 - 2 * Math.PI, RootMotionExtractor.YawOf(RootPose.Turned(0, 0, 0, 3.5)), 1e-12);
            var clip = SmallClip(4);
            var spin = new List<RootPose>();
            for (var i = 0; i < 4; i++) spin.Add(RootPose.Turned(0, 0, 0, 2.0 * i));
            var track = RootMotionExtractor.Extract(clip, spin, null).Track;
            Assert.AreEqual(6.0, track.Frames[3].Yaw, 1e-6);
        }

        [Test]
        public void RootTransform_ComposesInvertsAndPowers()
        {
            var a = RootTransform.About(1, 2, 0.5, 0.25, -1, 0.8);
            double x, y, z;
            a.Apply(1, 7, 2, out x, out y, out z);
            Assert.AreEqual(1.5, x, 1e-12, "the pivot only moves by the delta");
            Assert.AreEqual(7.25, y, 1e-12);
            Assert.AreEqual(1, z, 1e-12);
            var back = RootTransform.Compose(a.Inverse(), a);
            Assert.AreEqual(0, back.X, 1e-12);
            Assert.AreEqual(0, back.Z, 1e-12);
            Assert.AreEqual(0, back.Yaw, 1e-12);
            var thrice = RootTransform.Compose(a, RootTransform.Compose(a, a));
            var power = a.Power(3);
            Assert.AreEqual(thrice.X, power.X, 1e-12);
            Assert.AreEqual(thrice.Z, power.Z, 1e-12);
            Assert.AreEqual(thrice.Yaw, power.Yaw, 1e-12);
            var none = RootTransform.Compose(a.Power(-3), power);
            Assert.AreEqual(0, none.X, 1e-12);
            Assert.AreEqual(0, none.Z, 1e-12);
            // +Z turns to +X (Unity's turn about +Y).
            RootTransform.About(0, 0, 0, 0, 0, Math.PI / 2).Apply(0, 0, 1, out x, out y, out z);
            Assert.AreEqual(1, x, 1e-12);
            Assert.AreEqual(0, z, 1e-12);
        }

        [Test]
        public void ClipClock_FollowsTheShadersRules()
        {
            Assert.AreEqual(0.25, ClipClock.ClipTime(2.25, 1, AnimPlayMode.Loop), 1e-12);
            Assert.AreEqual(0.75, ClipClock.ClipTime(-0.25, 1, AnimPlayMode.Loop), 1e-12);
            Assert.AreEqual(1.0, ClipClock.ClipTime(3, 1, AnimPlayMode.Once));
            Assert.AreEqual(0.0, ClipClock.ClipTime(-3, 1, AnimPlayMode.Once));
            Assert.AreEqual(0.5, ClipClock.ClipTime(1.5, 1, AnimPlayMode.PingPong), 1e-12);
            Assert.AreEqual(1.0, ClipClock.ClipTime(1.0, 1, AnimPlayMode.PingPong), 1e-12);
            int f0, f1;
            double w;
            ClipClock.FramesAt(0.99, 1, 4, true, out f0, out f1, out w);
            Assert.AreEqual(new[] { 3, 0 }, new[] { f0, f1 });
            Assert.AreEqual(0.96, w, 1e-9);
            ClipClock.FramesAt(1.0, 1, 4, false, out f0, out f1, out w);
            Assert.AreEqual(new[] { 2, 3 }, new[] { f0, f1 });
            Assert.AreEqual(1.0, w);
            ClipClock.FramesAt(0.5 + 1e-4, 1, 4, true, out f0, out f1, out w);
            Assert.AreEqual(2, f0, "within a thousandth of a frame shows that frame");
            Assert.AreEqual(0, w);
        }
    }
}
