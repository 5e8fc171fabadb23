using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

namespace GPUAnimBaker.Offline
{
    /// <summary>
    /// Reads the vertex positions (`v` lines) of a Wavefront OBJ frame, in file order, and its normals
    /// (`vn` lines) when asked, by the contract of Documentation~/bundle-format.md ("OBJ frames") that
    /// gpuanim-check's reader follows too; Tools~/testcases/obj-frames.json holds the cases both are
    /// tested against.
    /// </summary>
    static class ObjReader
    {
        public const string NoVertices = "the file has no vertices ('v' lines); is it an OBJ frame?";
        public const string NoNormals = "the file has no normals ('vn' lines); export the frames with normals, or bake without them";

        public static float[] ReadPositions(string path) => Read(path, false, out _);

        /// <summary>The positions of the file at <paramref name="path"/> and, when <paramref name="withNormals"/>, its normals (else null).</summary>
        public static float[] Read(string path, bool withNormals, out float[] normals)
        {
            byte[] bytes;
            try
            {
                bytes = File.ReadAllBytes(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                throw new BakeException(path, $"cannot read the frame ({e.Message}); check that it is readable");
            }
            return Read(bytes, path, withNormals, out normals);
        }

        /// <summary>The positions of an OBJ file's bytes; <paramref name="path"/> names it in messages.</summary>
        public static float[] ReadPositions(byte[] bytes, string path) => Read(bytes, path, false, out _);

        /// <summary>
        /// The positions of an OBJ file's bytes and, when <paramref name="withNormals"/>, its normals, one per vertex
        /// (else null: normal lines are then not read at all); <paramref name="path"/> names it in messages.
        /// </summary>
        public static float[] Read(byte[] bytes, string path, bool withNormals, out float[] normals)
        {
            var xyz = new List<float>();
            var nxyz = withNormals ? new List<float>() : null;
            var position = bytes.Length >= 3 && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF ? 3 : 0;
            var lineNumber = 0;
            var tokens = new List<KeyValuePair<int, int>>();
            while (position < bytes.Length)
            {
                lineNumber++;
                var start = position;
                while (position < bytes.Length && bytes[position] != '\n' && bytes[position] != '\r') position++;
                var end = position;
                if (position < bytes.Length)
                {
                    if (bytes[position] == '\r' && position + 1 < bytes.Length && bytes[position + 1] == '\n') position++;
                    position++;
                }
                Tokenize(bytes, start, end, tokens);
                if (tokens.Count == 0 || bytes[tokens[0].Key] != 'v') continue;
                if (tokens[0].Value == 1) ReadTriple(bytes, tokens, xyz, path, lineNumber, false);
                else if (nxyz != null && tokens[0].Value == 2 && bytes[tokens[0].Key + 1] == 'n') ReadTriple(bytes, tokens, nxyz, path, lineNumber, true);
            }
            if (xyz.Count == 0) throw new BakeException(path, NoVertices);
            normals = null;
            if (nxyz != null)
            {
                if (nxyz.Count == 0) throw new BakeException(path, NoNormals);
                if (nxyz.Count != xyz.Count)
                    throw new BakeException(path,
                        $"the file has {nxyz.Count / 3} normals ('vn' lines) for {xyz.Count / 3} vertices; write one normal per vertex, in vertex order");
                normals = nxyz.ToArray();
            }
            return xyz.ToArray();
        }

        /// <summary>(start, length) of each run of bytes between spaces and tabs in [start, end).</summary>
        static void Tokenize(byte[] bytes, int start, int end, List<KeyValuePair<int, int>> tokens)
        {
            tokens.Clear();
            var i = start;
            while (i < end)
            {
                while (i < end && (bytes[i] == ' ' || bytes[i] == '\t')) i++;
                if (i == end) break;
                var first = i;
                while (i < end && bytes[i] != ' ' && bytes[i] != '\t') i++;
                tokens.Add(new KeyValuePair<int, int>(first, i - first));
            }
        }

        /// <summary>A <c>v</c> line's position or, with <paramref name="normal"/>, a <c>vn</c> line's normal.</summary>
        static void ReadTriple(byte[] bytes, List<KeyValuePair<int, int>> tokens, List<float> xyz, string path, int line, bool normal)
        {
            var vertex = xyz.Count / 3;
            var what = normal ? "normal" : "vertex";
            var fix = normal ? "fix the mesh's normals" : null;
            var values = new float[Math.Max(0, tokens.Count - 1)];
            for (var t = 1; t < tokens.Count; t++)
            {
                var token = tokens[t];
                var text = Encoding.UTF8.GetString(bytes, token.Key, token.Value);
                if (IsNonFiniteWord(bytes, token.Key, token.Value))
                    throw new BakeException($"{path}:{line}",
                        $"{what} {vertex} has the coordinate '{text}', which is not finite; {fix ?? "fix the mesh or the animation so every position is finite"}");
                if (!IsDecimal(bytes, token.Key, token.Value))
                    throw new BakeException($"{path}:{line}", $"cannot read the coordinate '{text}' as a number");
                values[t - 1] = (float)ParseDouble(text);
                if (float.IsInfinity(values[t - 1]))
                    throw new BakeException($"{path}:{line}",
                        $"{what} {vertex} has the coordinate '{text}', beyond the float range (±3.4e38); {fix ?? "fix the mesh or scale the model down"}");
            }
            if (values.Length < 3) throw new BakeException($"{path}:{line}", $"a '{(normal ? "vn" : "v")}' line needs three coordinates");
            if (normal && values[0] == 0f && values[1] == 0f && values[2] == 0f)
                throw new BakeException($"{path}:{line}", $"normal {vertex} has zero length; fix the mesh's normals");
            xyz.Add(values[0]);
            xyz.Add(values[1]);
            xyz.Add(values[2]);
        }

        /// <summary>
        /// The nearest double of a decimal number (the contract's grammar, checked before). Mono refuses
        /// to parse a value beyond the double range, where .NET Core returns infinity: that is the only
        /// way a checked number fails here, so it reads as an infinity, or as 0 for a negative exponent.
        /// </summary>
        static double ParseDouble(string text)
        {
            if (double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out var value)) return value;
            var e = text.IndexOfAny(new[] { 'e', 'E' });
            if (e >= 0 && e + 1 < text.Length && text[e + 1] == '-') return 0.0;
            return text[0] == '-' ? double.NegativeInfinity : double.PositiveInfinity;
        }

        /// <summary>ASCII <c>[+-]?(D+[.D*]|.D+)([eE][+-]?D+)?</c>.</summary>
        static bool IsDecimal(byte[] b, int start, int length)
        {
            var i = start;
            var end = start + length;
            if (i < end && (b[i] == '+' || b[i] == '-')) i++;
            var digits = 0;
            while (i < end && IsDigit(b[i]))
            {
                i++;
                digits++;
            }
            if (i < end && b[i] == '.')
            {
                i++;
                while (i < end && IsDigit(b[i]))
                {
                    i++;
                    digits++;
                }
            }
            if (digits == 0) return false;
            if (i < end && (b[i] == 'e' || b[i] == 'E'))
            {
                i++;
                if (i < end && (b[i] == '+' || b[i] == '-')) i++;
                var exponent = 0;
                while (i < end && IsDigit(b[i]))
                {
                    i++;
                    exponent++;
                }
                if (exponent == 0) return false;
            }
            return i == end;
        }

        static bool IsDigit(byte c) => c >= '0' && c <= '9';

        /// <summary><c>nan</c>, <c>inf</c> or <c>infinity</c>, any case, with an optional sign.</summary>
        static bool IsNonFiniteWord(byte[] b, int start, int length)
        {
            if (length > 0 && (b[start] == '+' || b[start] == '-'))
            {
                start++;
                length--;
            }
            if (length != 3 && length != 8) return false;
            var word = Encoding.ASCII.GetString(b, start, length).ToLowerInvariant();
            return word == "nan" || word == "inf" || word == "infinity";
        }
    }

    /// <summary>Orders frame files by natural sort: digit runs compare by value, so frame_2 comes before frame_10.</summary>
    sealed class NaturalOrder : IComparer<string>
    {
        public static readonly NaturalOrder Instance = new NaturalOrder();

        public int Compare(string a, string b)
        {
            int i = 0, j = 0;
            while (i < a.Length && j < b.Length)
            {
                if (IsDigit(a[i]) && IsDigit(b[j]))
                {
                    int startA = i, startB = j;
                    while (i < a.Length && IsDigit(a[i])) i++;
                    while (j < b.Length && IsDigit(b[j])) j++;
                    var runA = a.Substring(startA, i - startA).TrimStart('0');
                    var runB = b.Substring(startB, j - startB).TrimStart('0');
                    if (runA.Length != runB.Length) return runA.Length.CompareTo(runB.Length);
                    var byValue = string.CompareOrdinal(runA, runB);
                    if (byValue != 0) return byValue;
                }
                else
                {
                    if (a[i] != b[j]) return a[i].CompareTo(b[j]);
                    i++;
                    j++;
                }
            }
            if (i < a.Length || j < b.Length) return (a.Length - i).CompareTo(b.Length - j);
            return string.CompareOrdinal(a, b);
        }

        static bool IsDigit(char c) => c >= '0' && c <= '9';
    }
}
