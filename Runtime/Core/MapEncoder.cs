using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>The maps of a bake, with the plan and sampler params that decode them.</summary>
    internal sealed class BakeResult
    {
        public LayoutPlan Plan;
        public SamplerParams SamplerParams;
        public Bounds3 Bounds;

        /// <summary>Per map set, per file: texel data in texel order (see <see cref="PositionEncoder"/>).</summary>
        public byte[][][] Maps;
    }

    /// <summary>Turns sampled frames into maps. Engine-free: the Unity baker and the offline command both call it.</summary>
    internal static class MapEncoder
    {
        /// <summary>Validates <paramref name="input"/> and encodes every frame. Throws <see cref="BakeException"/> on bad input.</summary>
        public static BakeResult Encode(BakeInput input)
        {
            var vertexCount = Validate(input);
            var names = new List<string>();
            var frames = new List<int>();
            foreach (var clip in input.Clips)
            {
                names.Add(clip.Name);
                frames.Add(clip.Positions.Count);
            }
            var settings = input.Settings;
            var plan = LayoutPlan.Create(input.Name, settings.Precision, settings.Layout, vertexCount, settings.MaxWidth, settings.MaxHeight, names, frames,
                settings.NormalEncoding);

            var bounds = Bounds3.Empty;
            foreach (var clip in input.Clips)
                foreach (var frame in clip.Positions)
                    bounds.Encapsulate(frame);
            for (var axis = 0; axis < 3; axis++)
                if (settings.Precision != Precision.Half && bounds.Size(axis) > float.MaxValue)
                    throw new BakeException(input.Name,
                        $"the animation's bounds span {bounds.Size(axis):G4} on the {"xyz"[axis]} axis, beyond the float range, so no map can " +
                        "hold them; fix the far coordinates, or scale the model down");
            var samplerParams = SamplerParams.For(settings.Precision, bounds);

            var encoder = new PositionEncoder(settings.Precision, samplerParams);
            var maps = new byte[plan.Maps.Length][][];
            for (var m = 0; m < maps.Length; m++)
            {
                var map = plan.Maps[m];
                maps[m] = new byte[map.Files.Length][];
                foreach (var texture in map.Textures)
                    for (var f = 0; f < texture.Files.Length; f++)
                        maps[m][texture.FirstFile + f] = new byte[map.Width * map.Height * texture.Encoding.StoredBytesPerTexel];
            }
            // Every texture of the clip's map set, positions first: the positions' encoder needs the bounds and the
            // precision, every other stream encodes through its MapStream entry.
            for (var c = 0; c < input.Clips.Count; c++)
            {
                var placement = plan.Clips[c];
                var clip = input.Clips[c];
                var files = maps[placement.Map];
                foreach (var texture in plan.Maps[placement.Map].Textures)
                {
                    var values = clip.Frames(texture.Stream);
                    if (texture.Stream == StreamKind.Position)
                    {
                        for (var f = 0; f < values.Count; f++) encoder.EncodeFrame(values[f], f, placement, plan.Width, files);
                        continue;
                    }
                    var encode = MapStream.Of(texture.Stream).EncodeFrame;
                    for (var f = 0; f < values.Count; f++) encode(values[f], f, placement, plan.Width, files, texture.FirstFile);
                }
            }
            return new BakeResult { Plan = plan, SamplerParams = samplerParams, Bounds = bounds, Maps = maps };
        }

        /// <summary>Checks names, lengths, vertex counts and coordinates; returns the vertex count.</summary>
        public static int Validate(BakeInput input)
        {
            var model = string.IsNullOrEmpty(input.Name) ? "(unnamed model)" : input.Name;
            if (string.IsNullOrEmpty(input.Name)) throw new BakeException(model, "the bake has no name; give the model a name");
            if (input.Clips.Count == 0) throw new BakeException(model, "no clip to bake; include at least one clip");
            var vertexCount = -1;
            string firstSource = null;
            var normals = input.Settings.NormalEncoding;
            if (!string.IsNullOrEmpty(input.Settings.Normals) && (normals == null || normals.Stream != StreamKind.Normal))
                throw new BakeException(model, $"'{input.Settings.Normals}' is not a normal encoding; use {LayoutPlan.NormalEncodingNames}, or bake without normals");
            if (normals == null)
                foreach (var clip in input.Clips)
                    if (clip.Normals.Count > 0)
                        throw new BakeException($"clip '{clip.Name}'", "has normals but the bake stores none; choose a normal encoding, or leave the normals out");
            foreach (var clip in input.Clips)
            {
                var subject = $"clip '{clip.Name}'";
                if (float.IsNaN(clip.Length) || float.IsInfinity(clip.Length) || clip.Length <= 0f)
                    throw new BakeException(subject, $"the clip is {clip.Length} s long; give it a length greater than 0 (a zero-length clip has nothing to play)");
                if (clip.Positions.Count == 0) throw new BakeException(subject, "the clip has no frames");
                for (var f = 0; f < clip.Positions.Count; f++)
                {
                    var frame = clip.Positions[f];
                    if (frame == null || frame.Length == 0 || frame.Length % 3 != 0)
                        throw new BakeException(clip.SourceOf(f), "the frame has no positions, or a count that is not a multiple of 3");
                    var count = frame.Length / 3;
                    if (vertexCount < 0)
                    {
                        vertexCount = count;
                        firstSource = clip.SourceOf(f);
                    }
                    else if (count != vertexCount)
                        throw new BakeException(clip.SourceOf(f),
                            $"has {count} vertices but {firstSource} has {vertexCount}; every frame of every clip must have the same vertices in the same order");
                    CheckCoordinates(input.Settings.Precision, frame, clip.SourceOf(f));
                }
                if (normals != null) CheckNormals(clip, vertexCount);
                if (!input.Settings.AllowFarVertices && FarVertices.TryFind(clip.Positions, out var far))
                    throw new BakeException(clip.SourceOf(far.Frame), FarMessage(far));
            }
            return vertexCount;
        }

        /// <summary>One normal per vertex of every frame, each finite and of non-zero length.</summary>
        static void CheckNormals(ClipFrames clip, int vertexCount)
        {
            if (clip.Normals.Count != clip.Positions.Count)
                throw new BakeException($"clip '{clip.Name}'",
                    $"has normals for {clip.Normals.Count} of its {clip.Positions.Count} frames; give every frame its normals, or bake without normals");
            for (var f = 0; f < clip.Normals.Count; f++)
            {
                var normals = clip.Normals[f];
                if (normals == null || normals.Length != 3 * vertexCount)
                    throw new BakeException(clip.SourceOf(f),
                        $"has {(normals == null ? 0 : normals.Length / 3)} normals for {vertexCount} vertices; give every vertex its normal, in vertex order");
                for (var v = 0; v < vertexCount; v++)
                {
                    double x = normals[3 * v], y = normals[3 * v + 1], z = normals[3 * v + 2];
                    var length = Math.Sqrt(x * x + y * y + z * z);
                    if (double.IsNaN(length) || double.IsInfinity(length))
                        throw new BakeException(clip.SourceOf(f), $"normal {v} is not finite ({x}, {y}, {z}); fix the mesh's normals");
                    if (length == 0.0)
                        throw new BakeException(clip.SourceOf(f), $"normal {v} has zero length; fix the mesh's normals");
                }
            }
        }

        static string FarMessage(FarVertex far)
        {
            var c = System.Globalization.CultureInfo.InvariantCulture;
            return string.Format(c,
                "vertex {0} has {1} = {2:R}, {3:0} times the clip's size ({4:G4}) from the middle of its coordinates ({5:G4}); " +
                "one vertex this far off stretches the bounds, and so the precision, of every other vertex, and is almost always " +
                "a broken export or a vertex without bone weights. Fix the mesh, or bake with far vertices allowed " +
                "(gpuanim-bake --allow-far-vertices; in Unity, the bake window's 'Allow far vertices')",
                far.Vertex, far.AxisName, far.Value, far.Sizes, far.Size, far.Middle);
        }

        static void CheckCoordinates(Precision precision, float[] frame, string source)
        {
            for (var i = 0; i < frame.Length; i++)
            {
                var value = frame[i];
                if (float.IsNaN(value) || float.IsInfinity(value))
                    throw new BakeException(source, $"vertex {i / 3} has a coordinate that is {value}; fix the mesh or the animation so every position is finite");
                if (precision == Precision.Half && (value > HalfFloat.MaxValue || value < -HalfFloat.MaxValue))
                    throw new BakeException(source, $"vertex {i / 3} has a coordinate {value} beyond the half-float range (±{HalfFloat.MaxValue}); use an rgb24 precision mode or scale the model down");
            }
        }
    }
}
