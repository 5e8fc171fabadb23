using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// Merges the skinned renderers of a model into the one mesh the GPU animation draws: positions,
    /// kept channels, vertex ids and copy indices in uv3, one triangle list per material with the
    /// afterimage copies oldest to newest, the index format and bounds that hold every frame.
    /// </summary>
    internal static class MeshBuilder
    {
        /// <summary>
        /// Builds the mesh of <paramref name="parts"/> (in vertex-id order) with <paramref name="restPositions"/>
        /// (3 floats a vertex, root space) as its positions and <paramref name="animationBounds"/> (every
        /// frame of every clip) as the bounds of the live pose.
        /// </summary>
        public static BakedMesh Build(string model, IList<MeshPart> parts, float[] restPositions, Bounds3 animationBounds,
            MeshBuildSettings settings)
        {
            if (parts.Count == 0) throw new BakeException(model, "has no SkinnedMeshRenderer with a mesh; pick a model with a skinned mesh");
            var baseCount = 0;
            foreach (var part in parts) baseCount += part.VertexCount;
            if (baseCount < 1) throw new BakeException(model, "the skinned meshes have no vertices");
            if (restPositions == null || restPositions.Length != 3 * baseCount)
                throw new ArgumentException($"restPositions needs {3 * baseCount} floats", nameof(restPositions));
            if (animationBounds.IsEmpty) throw new ArgumentException("animation bounds are empty", nameof(animationBounds));

            var copies = settings.Copies;
            var mesh = new BakedMesh
            {
                BaseVertexCount = baseCount,
                Copies = copies,
                Uses32BitIndices = IndexFormatRule.Needs32Bit(model, baseCount, copies, settings.Allow32BitIndices)
            };
            mesh.Positions = Repeat(restPositions, copies);
            mesh.VertexIds = new float[2 * mesh.VertexCount];
            for (var c = 0; c < copies; c++)
                for (var v = 0; v < baseCount; v++)
                {
                    mesh.VertexIds[2 * (c * baseCount + v)] = v;
                    mesh.VertexIds[2 * (c * baseCount + v) + 1] = c;
                }

            mesh.Normals = Channel(mesh, parts, settings.Keep, MeshChannels.Normals, 3, p => p.Normals, new[] { 0f, 0f, 1f });
            mesh.Tangents = Channel(mesh, parts, settings.Keep, MeshChannels.Tangents, 4, p => p.Tangents, new[] { 1f, 0f, 0f, 1f });
            mesh.Colors = Channel(mesh, parts, settings.Keep, MeshChannels.Colors, 4, p => p.Colors, new[] { 1f, 1f, 1f, 1f });
            for (var uv = 0; uv < 8; uv++)
            {
                if (uv == MeshChannelNames.VertexIdUvChannel)
                {
                    foreach (var part in parts)
                        if (part.Uvs[uv] != null)
                        {
                            mesh.Notes.Add($"uv3 of {part.Name} was dropped: uv3 holds the vertex ids");
                            break;
                        }
                    continue;
                }
                var channel = uv;
                var dimension = 0;
                foreach (var part in parts)
                    if (part.Uvs[uv] != null) dimension = Math.Max(dimension, part.UvDimensions[uv]);
                if (dimension == 0) dimension = 2;
                mesh.UvDimensions[uv] = dimension;
                mesh.Uvs[uv] = Channel(mesh, parts, settings.Keep, MeshChannelNames.FromUvChannel(uv), dimension,
                    p => Widen(p.Uvs[channel], p.UvDimensions[channel], dimension, p.VertexCount), new float[dimension]);
                if (mesh.Uvs[uv] == null) mesh.UvDimensions[uv] = 0;
            }

            BuildSubmeshes(mesh, parts);
            mesh.Bounds = TrailBounds(animationBounds, settings);
            return mesh;
        }

        /// <summary>The bounds of the live pose moved by the largest offset step: copy k sits up to k steps away.</summary>
        public static Bounds3 TrailBounds(Bounds3 animationBounds, MeshBuildSettings settings)
        {
            var bounds = animationBounds;
            for (var k = 1; k < settings.Copies; k++)
            {
                var b = animationBounds;
                bounds.Encapsulate(new[]
                {
                    (float)(b.MinX + k * settings.MaxOffsetStepX), (float)(b.MinY + k * settings.MaxOffsetStepY), (float)(b.MinZ + k * settings.MaxOffsetStepZ),
                    (float)(b.MaxX + k * settings.MaxOffsetStepX), (float)(b.MaxY + k * settings.MaxOffsetStepY), (float)(b.MaxZ + k * settings.MaxOffsetStepZ)
                });
            }
            return bounds;
        }

        static void BuildSubmeshes(BakedMesh mesh, IList<MeshPart> parts)
        {
            var materials = new List<int>();
            var offsets = new int[parts.Count];
            for (int p = 0, offset = 0; p < parts.Count; offset += parts[p].VertexCount, p++)
            {
                offsets[p] = offset;
                var part = parts[p];
                if (part.Materials.Count != part.Submeshes.Count)
                    throw new ArgumentException($"{part.Name}: one material per submesh is needed");
                for (var s = 0; s < part.Submeshes.Count; s++)
                {
                    CheckTriangles(part, s);
                    if (!materials.Contains(part.Materials[s])) materials.Add(part.Materials[s]);
                }
            }

            mesh.Materials = materials.ToArray();
            mesh.Submeshes = new int[materials.Count][];
            for (var m = 0; m < materials.Count; m++)
            {
                var indices = new List<int>();
                // Oldest copy first, the live pose (copy 0) last: a trail is one draw per material.
                for (var c = mesh.Copies - 1; c >= 0; c--)
                    for (var p = 0; p < parts.Count; p++)
                        for (var s = 0; s < parts[p].Submeshes.Count; s++)
                        {
                            if (parts[p].Materials[s] != materials[m]) continue;
                            var shift = c * mesh.BaseVertexCount + offsets[p];
                            foreach (var index in parts[p].Submeshes[s]) indices.Add(index + shift);
                        }
                mesh.Submeshes[m] = indices.ToArray();
            }
        }

        static void CheckTriangles(MeshPart part, int submesh)
        {
            var triangles = part.Submeshes[submesh];
            if (triangles.Length % 3 != 0)
                throw new BakeException(part.Name, $"submesh {submesh} has {triangles.Length} indices, not whole triangles; " +
                                                   "re-export the mesh as triangles");
            foreach (var index in triangles)
                if (index < 0 || index >= part.VertexCount)
                    throw new BakeException(part.Name, $"submesh {submesh} uses vertex {index} of {part.VertexCount}; re-import the mesh");
        }

        /// <summary>A kept channel over every copy; parts without it get <paramref name="fill"/>; null when not kept or absent everywhere.</summary>
        static float[] Channel(BakedMesh mesh, IList<MeshPart> parts, MeshChannels keep, MeshChannels channel, int width,
            Func<MeshPart, float[]> source, float[] fill)
        {
            var present = new List<string>();
            var missing = new List<string>();
            foreach (var part in parts) (source(part) != null ? present : missing).Add(part.Name);
            if ((keep & channel) == 0) return null;
            if (present.Count == 0)
            {
                mesh.Notes.Add($"{channel.ToName()} were asked for but the source has none");
                return null;
            }
            if (missing.Count > 0)
                mesh.Notes.Add($"{channel.ToName()}: {string.Join(", ", missing.ToArray())} had none and got defaults");

            var one = new float[width * mesh.BaseVertexCount];
            var at = 0;
            foreach (var part in parts)
            {
                var data = source(part);
                if (data != null && data.Length != width * part.VertexCount)
                    throw new ArgumentException($"{part.Name}: {channel.ToName()} needs {width * part.VertexCount} floats");
                for (var v = 0; v < part.VertexCount; v++, at += width)
                    for (var i = 0; i < width; i++)
                        one[at + i] = data != null ? data[width * v + i] : fill[i];
            }
            mesh.Kept |= channel;
            return Repeat(one, mesh.Copies);
        }

        /// <summary>Pads a uv channel of <paramref name="from"/> components to <paramref name="to"/> with zeros.</summary>
        static float[] Widen(float[] data, int from, int to, int vertexCount)
        {
            if (data == null || from == to) return data;
            var wide = new float[to * vertexCount];
            for (var v = 0; v < vertexCount; v++)
                for (var i = 0; i < from; i++)
                    wide[to * v + i] = data[from * v + i];
            return wide;
        }

        static float[] Repeat(float[] data, int times)
        {
            var result = new float[data.Length * times];
            for (var t = 0; t < times; t++) Array.Copy(data, 0, result, t * data.Length, data.Length);
            return result;
        }
    }
}
