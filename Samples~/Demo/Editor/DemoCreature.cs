using System;
using System.Collections.Generic;

namespace GPUAnimBaker.Samples.Demo
{
    /// <summary>One float curve of the demo clip: a Transform property of the bone at <see cref="Path"/>.</summary>
    public sealed class DemoCurve
    {
        /// <summary>The bone's path below the creature's root, as AnimationClip.SetCurve takes it ("Bone0/Bone1").</summary>
        public string Path;

        /// <summary>The Transform property: "localRotation.x" .. "localRotation.w" or "localPosition.x" .. "localPosition.z".</summary>
        public string Property;

        /// <summary>Key times (seconds), values and slopes (value per second), one of each per key.</summary>
        public double[] Times, Values, Slopes;
    }

    /// <summary>
    /// The demo sample's creature, built without the engine so it can be tested under mono: a tapered
    /// tube standing on +Y (Unity's up), skinned to a chain of bones, with one looping clip in which
    /// the chain sways in a figure of eight and the root bobs. Every number the Unity side needs
    /// (mesh arrays, bone weights, bone hierarchy, curve keys) comes from here; the Unity side only
    /// copies them into a Mesh, Transforms and a Legacy AnimationClip.
    /// </summary>
    public sealed class DemoCreature
    {
        /// <summary>The clip's name.</summary>
        public const string ClipName = "Sway";

        /// <summary>Clip length, seconds; every motion has a whole number of cycles in it, so it loops seamlessly.</summary>
        public const double ClipLength = 2.0;

        /// <summary>Keys per second of every curve (the bake samples the clip at its own frame rate).</summary>
        public const int KeysPerSecond = 30;

        /// <summary>Frame rate stored in the clip: the bake takes ClosestPowerOfTwo(rate x length) = 64 frames.</summary>
        public const float FrameRate = 30f;

        public const float Height = 2f, BaseRadius = 0.28f, TipRadius = 0.06f;
        public const int Rings = 16, Sides = 12, BoneCount = 4;

        // Sway amplitudes (degrees) of each bone around Z (side to side) and X (front to back), the
        // phase lag per bone (radians) and the root's bob (units).
        static readonly double[] SwayZ = { 6, 16, 22, 28 };
        static readonly double[] SwayX = { 3, 8, 12, 16 };
        const double PhaseLag = 0.7, Bob = 0.08;

        /// <summary>Vertex positions (x, y, z per vertex), in the creature's root space.</summary>
        public readonly float[] Positions;

        /// <summary>Vertex normals (x, y, z per vertex), outward.</summary>
        public readonly float[] Normals;

        /// <summary>UV (u, v per vertex): u around the tube, v up it.</summary>
        public readonly float[] Uvs;

        /// <summary>Triangle indices, three per triangle, clockwise seen from outside (Unity's front face).</summary>
        public readonly int[] Triangles;

        /// <summary>The two bones that move each vertex, and their weights (which sum to 1; the first weighs most).</summary>
        public readonly int[] BoneIndex0, BoneIndex1;

        public readonly float[] Weight0, Weight1;

        /// <summary>Bone names, parents (-1 for the root bone) and rest positions relative to the parent (x, y, z per bone).</summary>
        public readonly string[] BoneNames;

        public readonly int[] BoneParents;
        public readonly float[] BoneLocalPositions;

        public DemoCreature()
        {
            var count = VertexCount;
            Positions = new float[count * 3];
            Normals = new float[count * 3];
            Uvs = new float[count * 2];
            BoneIndex0 = new int[count];
            BoneIndex1 = new int[count];
            Weight0 = new float[count];
            Weight1 = new float[count];
            var slope = (BaseRadius - TipRadius) / Height; // the wall leans in by this much per unit up
            var normalY = slope / Math.Sqrt(1 + slope * slope);
            var normalXZ = 1 / Math.Sqrt(1 + slope * slope);
            for (var ring = 0; ring <= Rings; ring++)
            {
                var v = (double)ring / Rings;
                var y = v * Height;
                var radius = BaseRadius + (TipRadius - BaseRadius) * v;
                for (var side = 0; side <= Sides; side++)
                {
                    var u = (double)side / Sides;
                    var angle = 2 * Math.PI * u;
                    var i = ring * (Sides + 1) + side;
                    Set(Positions, i, radius * Math.Cos(angle), y, radius * Math.Sin(angle));
                    Set(Normals, i, normalXZ * Math.Cos(angle), normalY, normalXZ * Math.Sin(angle));
                    Uvs[i * 2] = (float)u;
                    Uvs[i * 2 + 1] = (float)(v * 0.95);
                    Weigh(i, y);
                }
            }
            var tip = count - 1;
            Set(Positions, tip, 0, Height + TipRadius, 0);
            Set(Normals, tip, 0, 1, 0);
            Uvs[tip * 2] = 0.5f;
            Uvs[tip * 2 + 1] = 1f;
            Weigh(tip, Height);

            var triangles = new List<int>();
            for (var ring = 0; ring < Rings; ring++)
                for (var side = 0; side < Sides; side++)
                {
                    int a = ring * (Sides + 1) + side, b = a + 1, c = a + Sides + 1, d = c + 1;
                    // Around +Y with angle growing from +X towards +Z: (a, c, b) faces outward in Unity's left-handed space.
                    triangles.AddRange(new[] { a, c, b, b, c, d });
                }
            var top = Rings * (Sides + 1);
            for (var side = 0; side < Sides; side++) triangles.AddRange(new[] { top + side, tip, top + side + 1 });
            Triangles = triangles.ToArray();

            BoneNames = new string[BoneCount];
            BoneParents = new int[BoneCount];
            BoneLocalPositions = new float[BoneCount * 3];
            for (var b = 0; b < BoneCount; b++)
            {
                BoneNames[b] = "Bone" + b;
                BoneParents[b] = b - 1;
                BoneLocalPositions[b * 3 + 1] = b == 0 ? 0f : BoneSpacing;
            }
        }

        /// <summary>Vertices: (Rings + 1) rings of (Sides + 1), the seam doubled for the UVs, and the tip.</summary>
        public static int VertexCount => (Rings + 1) * (Sides + 1) + 1;

        /// <summary>Distance between bones along the tube.</summary>
        public static float BoneSpacing => Height / BoneCount;

        /// <summary>Path of bone <paramref name="bone"/> below the root ("Bone0/Bone1/Bone2").</summary>
        public string PathOf(int bone) => bone < 0 ? "" : BoneParents[bone] < 0 ? BoneNames[bone] : PathOf(BoneParents[bone]) + "/" + BoneNames[bone];

        /// <summary>
        /// Local rotation (x, y, z, w) of a bone at <paramref name="time"/>: a sway around Z, then around
        /// X, each a whole number of cycles per clip and lagging up the chain.
        /// </summary>
        public static double[] Rotation(int bone, double time)
        {
            var phase = 2 * Math.PI * time / ClipLength - PhaseLag * bone;
            var z = Quat.AxisAngle(2, SwayZ[bone] * Math.PI / 180 * Math.Sin(phase));
            var x = Quat.AxisAngle(0, SwayX[bone] * Math.PI / 180 * Math.Sin(2 * phase));
            return Quat.Multiply(z, x);
        }

        /// <summary>Local position (x, y, z) of a bone at <paramref name="time"/>: the rest position, and the root bobs twice per clip.</summary>
        public double[] Position(int bone, double time)
        {
            var rest = new double[] { BoneLocalPositions[bone * 3], BoneLocalPositions[bone * 3 + 1], BoneLocalPositions[bone * 3 + 2] };
            if (BoneParents[bone] < 0) rest[1] += Bob * (1 - Math.Cos(4 * Math.PI * time / ClipLength)) / 2;
            return rest;
        }

        /// <summary>The clip: 4 rotation curves per bone and 3 position curves for the root, keyed at <see cref="KeysPerSecond"/> with exact slopes.</summary>
        public List<DemoCurve> Curves()
        {
            var keys = (int)Math.Round(ClipLength * KeysPerSecond) + 1;
            var curves = new List<DemoCurve>();
            const double h = 1e-4; // slopes by central difference of the exact motion
            for (var bone = 0; bone < BoneCount; bone++)
            {
                var b = bone;
                for (var c = 0; c < 4; c++)
                {
                    var component = c;
                    curves.Add(Curve(PathOf(bone), "localRotation." + "xyzw"[c], keys, t => Rotation(b, t)[component], h));
                }
                if (BoneParents[bone] >= 0) continue;
                for (var c = 0; c < 3; c++)
                {
                    var component = c;
                    curves.Add(Curve(PathOf(bone), "localPosition." + "xyz"[c], keys, t => Position(b, t)[component], h));
                }
            }
            return curves;
        }

        /// <summary>
        /// Linear-blend skinning of the mesh at <paramref name="time"/> with the exact motion (what
        /// SkinnedMeshRenderer.BakeMesh gives at a key time): positions, x, y, z per vertex.
        /// </summary>
        public double[] Pose(double time)
        {
            // World transform of each bone: rotation and translation, parents before children.
            var rotations = new double[BoneCount][];
            var origins = new double[BoneCount][];
            for (var b = 0; b < BoneCount; b++)
            {
                var local = Rotation(b, time);
                var offset = Position(b, time);
                var parent = BoneParents[b];
                rotations[b] = parent < 0 ? local : Quat.Multiply(rotations[parent], local);
                origins[b] = parent < 0 ? offset : Add(origins[parent], Quat.Rotate(rotations[parent], offset));
            }
            var pose = new double[VertexCount * 3];
            for (var i = 0; i < VertexCount; i++)
            {
                var moved = new double[3];
                Accumulate(moved, i, BoneIndex0[i], Weight0[i], rotations, origins);
                Accumulate(moved, i, BoneIndex1[i], Weight1[i], rotations, origins);
                Array.Copy(moved, 0, pose, i * 3, 3);
            }
            return pose;
        }

        /// <summary>Rest position of bone <paramref name="bone"/> in root space (the bones' rest rotations are identity).</summary>
        public double[] RestOrigin(int bone)
        {
            var origin = new double[3];
            for (var b = bone; b >= 0; b = BoneParents[b])
                for (var c = 0; c < 3; c++) origin[c] += BoneLocalPositions[b * 3 + c];
            return origin;
        }

        void Accumulate(double[] moved, int vertex, int bone, float weight, double[][] rotations, double[][] origins)
        {
            if (weight == 0f) return;
            var rest = RestOrigin(bone);
            var local = new double[3];
            for (var c = 0; c < 3; c++) local[c] = Positions[vertex * 3 + c] - rest[c];
            var world = Add(origins[bone], Quat.Rotate(rotations[bone], local));
            for (var c = 0; c < 3; c++) moved[c] += weight * world[c];
        }

        // Each vertex follows the two bones around its height, blending linearly between them.
        void Weigh(int vertex, double y)
        {
            var s = Math.Min(y / BoneSpacing, BoneCount - 1);
            var lower = Math.Min((int)Math.Floor(s), BoneCount - 1);
            var t = s - lower;
            var upper = Math.Min(lower + 1, BoneCount - 1);
            var near = t <= 0.5;
            BoneIndex0[vertex] = near ? lower : upper;
            BoneIndex1[vertex] = near ? upper : lower;
            Weight0[vertex] = (float)(near ? 1 - t : t);
            Weight1[vertex] = upper == lower ? 0f : 1f - Weight0[vertex];
            if (upper == lower) Weight0[vertex] = 1f;
        }

        static DemoCurve Curve(string path, string property, int keys, Func<double, double> value, double h)
        {
            var curve = new DemoCurve { Path = path, Property = property, Times = new double[keys], Values = new double[keys], Slopes = new double[keys] };
            for (var k = 0; k < keys; k++)
            {
                var t = ClipLength * k / (keys - 1);
                curve.Times[k] = t;
                curve.Values[k] = value(t);
                curve.Slopes[k] = (value(t + h) - value(t - h)) / (2 * h);
            }
            return curve;
        }

        static void Set(float[] array, int i, double x, double y, double z)
        {
            array[i * 3] = (float)x;
            array[i * 3 + 1] = (float)y;
            array[i * 3 + 2] = (float)z;
        }

        static double[] Add(double[] a, double[] b) => new[] { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
    }

    /// <summary>Quaternions as (x, y, z, w) arrays, with Unity's conventions (q1 * q2 rotates by q2, then q1).</summary>
    public static class Quat
    {
        /// <summary>A rotation of <paramref name="radians"/> around axis 0 (X), 1 (Y) or 2 (Z).</summary>
        public static double[] AxisAngle(int axis, double radians)
        {
            var q = new double[4];
            q[axis] = Math.Sin(radians / 2);
            q[3] = Math.Cos(radians / 2);
            return q;
        }

        public static double[] Multiply(double[] a, double[] b) => new[]
        {
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] + a[1] * b[3] + a[2] * b[0] - a[0] * b[2],
            a[3] * b[2] + a[2] * b[3] + a[0] * b[1] - a[1] * b[0],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]
        };

        /// <summary>The vector <paramref name="v"/> rotated by <paramref name="q"/>.</summary>
        public static double[] Rotate(double[] q, double[] v)
        {
            var r = Multiply(Multiply(q, new[] { v[0], v[1], v[2], 0 }), new[] { -q[0], -q[1], -q[2], q[3] });
            return new[] { r[0], r[1], r[2] };
        }
    }
}
