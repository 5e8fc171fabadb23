using System;

namespace GPUAnimBaker
{
    /// <summary>The attribute a map stream stores per vertex and frame.</summary>
    internal enum StreamKind
    {
        /// <summary>Object-space positions.</summary>
        Position,
        /// <summary>Object-space unit normals.</summary>
        Normal
    }

    /// <summary>
    /// Writes one frame of a stream into a map set's file buffers: <paramref name="values"/> holds vertexCount
    /// values of 3 floats each, written for <paramref name="frame"/> at <paramref name="placement"/>'s rows into
    /// the stream's texture, whose files start at <paramref name="firstFile"/> of <paramref name="files"/>
    /// (<paramref name="width"/> texels wide).
    /// </summary>
    internal delegate void StreamFrameEncoder(float[] values, int frame, ClipPlacement placement, int width, byte[][] files, int firstFile);

    /// <summary>
    /// Everything about one stream, in one place: its semantic name in manifests, the shader property of its
    /// (first) texture, and the encoder that writes one frame of it. A new stream is one more
    /// <see cref="StreamKind"/> value and one more entry in <see cref="All"/> (plus its encodings below).
    /// </summary>
    internal sealed class MapStream
    {
        /// <summary>The stream.</summary>
        public readonly StreamKind Kind;

        /// <summary>Its <c>semantic</c> in manifests (<c>streams[]</c>) and <c>stream</c> of <c>maps[].textures[]</c>.</summary>
        public readonly string Semantic;

        /// <summary>The material property of its texture (of the first, for a stream of several textures).</summary>
        public readonly string ShaderProperty;

        /// <summary>
        /// Writes one frame of it; null for positions, whose encode depends on the bake's bounds and precision
        /// (<see cref="PositionEncoder"/>, which <see cref="MapEncoder"/> calls itself).
        /// </summary>
        public readonly StreamFrameEncoder EncodeFrame;

        MapStream(StreamKind kind, string semantic, string shaderProperty, StreamFrameEncoder encodeFrame)
        {
            Kind = kind;
            Semantic = semantic;
            ShaderProperty = shaderProperty;
            EncodeFrame = encodeFrame;
        }

        /// <summary>Every stream, in <see cref="StreamKind"/> order.</summary>
        public static readonly MapStream[] All =
        {
            new MapStream(StreamKind.Position, "position", ShaderPropertyNames.AnimMap, null),
            new MapStream(StreamKind.Normal, "normal", ShaderPropertyNames.AnimNormalMap,
                (values, frame, placement, width, files, firstFile) => NormalEncoder.EncodeFrame(values, frame, placement, width, files[firstFile])),
        };

        /// <summary>The description of <paramref name="stream"/>.</summary>
        public static MapStream Of(StreamKind stream) => All[(int)stream];
    }

    /// <summary>
    /// Everything about one way of storing an attribute in map textures, in one place: the names it has
    /// in job files, manifests, map names and shaders, its texture format and files, its bytes and its
    /// filtering. The position encodings are the <see cref="Precision"/> modes; a new encoding is one
    /// more entry in <see cref="All"/> (plus its encoder and its shader decode).
    /// </summary>
    internal sealed class MapEncoding
    {
        /// <summary>The name in job files, manifests and the docs, for example <c>rgb24-axis</c>.</summary>
        public readonly string Name;

        /// <summary>The stream this encoding stores.</summary>
        public readonly StreamKind Stream;

        /// <summary>The suffix of map names, for example <c>RGB24Axis</c>.</summary>
        public readonly string FileToken;

        /// <summary>
        /// The material keyword that selects its shader decode, or null for the only encoding of its stream,
        /// which the shaders decode without one (oct24: the lit shaders read <c>_HasAnimNormals</c>).
        /// </summary>
        public readonly string Keyword;

        /// <summary>Unity's texture format of its textures.</summary>
        public readonly TextureFormatName TextureFormat;

        /// <summary>
        /// The suffixes of the textures one map set holds, in order: one empty suffix for one texture, or
        /// <c>_Hi</c> and <c>_Lo</c> (high bytes first) for the two of <c>rgb24x2</c>.
        /// </summary>
        public readonly string[] FileSuffixes;

        /// <summary>Largest stored integer per channel (255, 65535), or 0 for half floats.</summary>
        public readonly int Levels;

        /// <summary>Whether hardware bilinear filtering between two adjacent frame rows decodes correctly.</summary>
        public readonly bool Filterable;

        MapEncoding(string name, StreamKind stream, string fileToken, string keyword, TextureFormatName format,
            string[] suffixes, int levels, bool filterable)
        {
            Name = name;
            Stream = stream;
            FileToken = fileToken;
            Keyword = keyword;
            TextureFormat = format;
            FileSuffixes = suffixes;
            Levels = levels;
            Filterable = filterable;
        }

        /// <summary>Textures per map set.</summary>
        public int TexturesPerSet => FileSuffixes.Length;

        /// <summary>Bytes a texel takes as stored (3 for RGB24, 8 for RGBAHalf).</summary>
        public int StoredBytesPerTexel => TextureFormat == TextureFormatName.RGBAHalf ? 8 : 3;

        /// <summary>
        /// Bytes a texel takes on most GPUs, which have no 3-byte format and expand RGB24 to RGBA32 when the
        /// texture loads (Unity's TextureFormat.RGB24 notes it): 4 for RGB24, 8 for RGBAHalf.
        /// </summary>
        public int GpuBytesPerTexel => TextureFormat == TextureFormatName.RGBAHalf ? 8 : 4;

        /// <summary>The bundle file extension of its textures: <c>.png</c> (8-bit) or <c>.npy</c> (half floats).</summary>
        public string FileExtension => TextureFormat == TextureFormatName.RGBAHalf ? ".npy" : ".png";

        /// <summary>The position encodings, in <see cref="Precision"/> order, then the normal encodings.</summary>
        public static readonly MapEncoding[] All =
        {
            new MapEncoding("rgb24", StreamKind.Position, "RGB24", "_PRECISION_RGB24", TextureFormatName.RGB24, new[] { "" }, 255, true),
            new MapEncoding("rgb24-axis", StreamKind.Position, "RGB24Axis", "_PRECISION_RGB24_AXIS", TextureFormatName.RGB24, new[] { "" }, 255, true),
            new MapEncoding("rgb24x2", StreamKind.Position, "RGB24x2", "_PRECISION_RGB24X2", TextureFormatName.RGB24, new[] { "_Hi", "_Lo" }, 65535, false),
            // Half-float filtering is not exact enough at texel centres on every GPU (Mesa llvmpipe blends
            // in 1/256 of the next row), so half maps are point-sampled and blended in the shader.
            new MapEncoding("half", StreamKind.Position, "RGBAHalf", "_PRECISION_HALF", TextureFormatName.RGBAHalf, new[] { "" }, 0, false),
            // The packed 12-bit codes do not interpolate (NormalOct24).
            new MapEncoding("oct24", StreamKind.Normal, "Oct24", null, TextureFormatName.RGB24, new[] { "" }, 4095, false),
        };

        /// <summary>The encoding of a position precision mode.</summary>
        public static MapEncoding Of(Precision precision) => All[(int)precision];

        /// <summary>The encoding of that name, or null.</summary>
        public static MapEncoding Named(string name) => Array.Find(All, e => e.Name == name);

        /// <summary>The encodings of one stream, in table order.</summary>
        public static MapEncoding[] For(StreamKind stream) => Array.FindAll(All, e => e.Stream == stream);
    }
}
