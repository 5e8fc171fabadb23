using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>The texture(s) of one stream in a map set.</summary>
    internal sealed class MapTexturePlan
    {
        public StreamKind Stream;
        public MapEncoding Encoding;

        /// <summary>The texture (asset) name, without extension.</summary>
        public string Name;

        /// <summary>Its files in a bundle: one, or high then low bytes for rgb24x2.</summary>
        public string[] Files;

        /// <summary>Where its files start in the map set's <see cref="MapSetPlan.Files"/>.</summary>
        public int FirstFile;
    }

    /// <summary>One map set: its size, the clips it holds and the textures of every stream, which share one texel address.</summary>
    internal sealed class MapSetPlan
    {
        /// <summary>The position texture's name.</summary>
        public string Name;
        public int Width;
        public int Height;

        /// <summary>One entry per stream: the positions first, then the normals when the bake stores them.</summary>
        public MapTexturePlan[] Textures;

        /// <summary>Every file of every stream, in <see cref="Textures"/> order (the encoders' buffer order).</summary>
        public string[] Files;

        public readonly List<int> Clips = new List<int>();

        /// <summary>The texture whose files include file <paramref name="file"/> of <see cref="Files"/>.</summary>
        public MapTexturePlan TextureOfFile(int file) =>
            Array.Find(Textures, t => file >= t.FirstFile && file < t.FirstFile + t.Files.Length);

        /// <summary>The texture of <paramref name="stream"/>, or null when the bake does not store it.</summary>
        public MapTexturePlan Texture(StreamKind stream) => Array.Find(Textures, t => t.Stream == stream);
    }

    /// <summary>Where a clip's frames are: which map set, from which row.</summary>
    internal readonly struct ClipPlacement
    {
        public readonly int Map;
        public readonly int FirstRow;
        public readonly int FrameCount;
        public readonly int RowsPerFrame;

        public ClipPlacement(int map, int firstRow, int frames, int rowsPerFrame)
        {
            Map = map;
            FirstRow = firstRow;
            FrameCount = frames;
            RowsPerFrame = rowsPerFrame;
        }

        /// <summary>Texel of vertex <paramref name="vertex"/> of frame <paramref name="frame"/>, for a map <paramref name="width"/> wide.</summary>
        public void Texel(int vertex, int frame, int width, out int x, out int y)
        {
            x = vertex % width;
            y = FirstRow + frame * RowsPerFrame + vertex / width;
        }
    }

    /// <summary>Sizes and placement of every map of a bake, decided before anything is sampled.</summary>
    internal sealed class LayoutPlan
    {
        /// <summary>The size OpenGL ES 3.0 guarantees for a texture side.</summary>
        public const int DefaultMaxWidth = 2048;

        /// <summary>Unity's largest texture side.</summary>
        public const int MaxTextureSize = 16384;

        /// <summary>
        /// The default tallest map: 4096, which every OpenGL ES 3.0 GPU of the last years takes
        /// (ES 3.0 itself guarantees 2048; many mobile GPUs stop at 4096 or 8192). An atlas that
        /// would be taller continues in another map set.
        /// </summary>
        public const int DefaultMaxHeight = 4096;

        public Precision Precision { get; private set; }
        public Layout Layout { get; private set; }
        public int VertexCount { get; private set; }
        public int MaxWidth { get; private set; }
        public int MaxHeight { get; private set; }
        public int Width { get; private set; }
        public int RowsPerFrame { get; private set; }
        public MapSetPlan[] Maps { get; private set; }
        public ClipPlacement[] Clips { get; private set; }

        /// <summary>The normal stream's encoding, or null when the bake stores no normals.</summary>
        public MapEncoding Normals { get; private set; }

        /// <summary>Bytes the maps take as stored (3 per RGB24 texel, 8 per RGBAHalf texel; no mipmaps).</summary>
        public long TextureBytes => MapBytes(e => e.StoredBytesPerTexel);

        /// <summary>
        /// Bytes the maps take on most GPUs, which have no 3-byte format and expand RGB24 to RGBA32
        /// when the texture loads (Unity's TextureFormat.RGB24 notes it): 4 per RGB24 texel.
        /// </summary>
        public long GpuTextureBytes => MapBytes(e => e.GpuBytesPerTexel);

        long MapBytes(Func<MapEncoding, int> perTexel)
        {
            long total = 0;
            foreach (var map in Maps)
                foreach (var texture in map.Textures)
                    total += (long)map.Width * map.Height * perTexel(texture.Encoding) * texture.Files.Length;
            return total;
        }

        /// <summary>
        /// Plans the maps for clips of <paramref name="clipFrames"/> frames each. Vertices wrap over
        /// several rows when there are more than <paramref name="maxWidth"/>. No map is taller than
        /// <paramref name="maxHeight"/>: in atlas layout a clip that would make the map set taller
        /// starts the next one (<c>Atlas2</c>, <c>Atlas3</c>, ...); a clip taller on its own is refused.
        /// </summary>
        public static LayoutPlan Create(string modelName, Precision precision, Layout layout, int vertexCount,
            int maxWidth, int maxHeight, IList<string> clipNames, IList<int> clipFrames, MapEncoding normals = null)
        {
            if (normals != null && normals.Stream != StreamKind.Normal)
                throw new BakeException(modelName, $"'{normals.Name}' is not a normal encoding; use one of {NormalEncodingNames}");
            if (vertexCount < 1) throw new BakeException(modelName, "the mesh has no vertices");
            if (maxWidth < 1 || maxWidth > MaxTextureSize)
                throw new BakeException(modelName, $"max width {maxWidth} is out of range; use 1 to {MaxTextureSize} (default {DefaultMaxWidth})");
            if (maxHeight < 1 || maxHeight > MaxTextureSize)
                throw new BakeException(modelName, $"max height {maxHeight} is out of range; use 1 to {MaxTextureSize} (default {DefaultMaxHeight})");
            if (clipNames.Count == 0 || clipNames.Count != clipFrames.Count)
                throw new BakeException(modelName, "no clip to bake; include at least one clip");
            RequireUniqueNames(modelName, clipNames);

            var rowsPerFrame = (vertexCount + maxWidth - 1) / maxWidth;
            var width = (vertexCount + rowsPerFrame - 1) / rowsPerFrame;
            var plan = new LayoutPlan
            {
                Precision = precision,
                Layout = layout,
                VertexCount = vertexCount,
                MaxWidth = maxWidth,
                MaxHeight = maxHeight,
                Width = width,
                RowsPerFrame = rowsPerFrame,
                Normals = normals
            };
            // The streams stored besides positions, in texture order: another stream is one more entry.
            var streams = new List<MapEncoding>();
            if (normals != null) streams.Add(normals);

            var maps = new List<MapSetPlan>();
            var clips = new ClipPlacement[clipNames.Count];
            MapSetPlan atlas = null;
            for (var i = 0; i < clipNames.Count; i++)
            {
                if (clipFrames[i] < 1) throw new BakeException(clipNames[i], "the clip has no frames");
                var rows = (long)clipFrames[i] * rowsPerFrame;
                if (rows > maxHeight)
                    throw new BakeException(clipNames[i],
                        $"the clip's map would be {rows} texels high ({clipFrames[i]} frames of {rowsPerFrame} row(s)), more than the " +
                        $"max height {maxHeight}; lower the sample rate (fewer frames)" +
                        (rowsPerFrame > 1 && maxWidth < MaxTextureSize ? ", raise the max width (fewer rows per frame)" : "") +
                        (maxHeight < MaxTextureSize ? $", or raise the max height (up to {MaxTextureSize}, where every target GPU takes it)" : ", or split the clip"));
                MapSetPlan map;
                if (layout == Layout.Atlas)
                {
                    if (atlas == null || atlas.Height + rows > maxHeight)
                    {
                        var part = maps.Count == 0 ? null : (maps.Count + 1).ToString(System.Globalization.CultureInfo.InvariantCulture);
                        maps.Add(atlas = NewMap(modelName, null, precision, streams, width, part));
                    }
                    map = atlas;
                }
                else
                {
                    map = NewMap(modelName, clipNames[i], precision, streams, width, null);
                    maps.Add(map);
                }
                clips[i] = new ClipPlacement(maps.IndexOf(map), map.Height, clipFrames[i], rowsPerFrame);
                map.Height += (int)rows;
                map.Clips.Add(i);
            }
            plan.Maps = maps.ToArray();
            plan.Clips = clips;
            return plan;
        }

        /// <summary>A map set: the positions' texture, then one texture per encoding of <paramref name="streams"/>.</summary>
        static MapSetPlan NewMap(string model, string clip, Precision precision, List<MapEncoding> streams, int width, string atlasPart)
        {
            var encodings = new List<MapEncoding> { MapEncoding.Of(precision) };
            encodings.AddRange(streams);
            var textures = new List<MapTexturePlan>();
            var files = new List<string>();
            foreach (var encoding in encodings)
            {
                var texture = NewTexture(model, clip, encoding, atlasPart, files.Count);
                textures.Add(texture);
                files.AddRange(texture.Files);
            }
            return new MapSetPlan { Name = textures[0].Name, Width = width, Textures = textures.ToArray(), Files = files.ToArray() };
        }

        static MapTexturePlan NewTexture(string model, string clip, MapEncoding encoding, string atlasPart, int firstFile)
        {
            var name = OutputNames.TextureName(model, clip, encoding, atlasPart);
            var files = OutputNames.TextureFiles(name, encoding);
            foreach (var file in files) OutputNames.RequireShortEnough(file, clip ?? model);
            return new MapTexturePlan { Stream = encoding.Stream, Encoding = encoding, Name = name, Files = files, FirstFile = firstFile };
        }

        /// <summary>The names of the normal encodings, for messages.</summary>
        public static string NormalEncodingNames => string.Join(" | ", Array.ConvertAll(MapEncoding.For(StreamKind.Normal), e => e.Name));

        static void RequireUniqueNames(string model, IList<string> clipNames)
        {
            var seen = new Dictionary<string, string>(StringComparer.OrdinalIgnoreCase);
            foreach (var name in clipNames)
            {
                if (string.IsNullOrEmpty(name)) throw new BakeException(model, "a clip has no name; give every clip a name");
                var file = OutputNames.Sanitize(name);
                OutputNames.RequireShortEnough(file, name.Length > 40 ? name.Substring(0, 40) + "…" : name);
                if (seen.TryGetValue(file, out var other))
                    throw new BakeException(model,
                        $"clips '{other}' and '{name}' would write the same files ('{file}'); rename one of them");
                seen.Add(file, name);
            }
        }
    }
}
