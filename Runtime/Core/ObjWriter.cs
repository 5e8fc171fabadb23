using System.Globalization;
using System.IO;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>
    /// Writes a reference frame: one Wavefront OBJ <c>v</c> line per vertex, in vertex-id order, then, when the bake
    /// stores normals, one <c>vn</c> line per vertex in the same order.
    /// </summary>
    internal static class ObjWriter
    {
        /// <summary><paramref name="xyz"/>: 3 floats a vertex, written as the shortest text that reads back as the same float.</summary>
        public static string Positions(float[] xyz)
        {
            var text = new StringBuilder(xyz.Length * 12);
            for (var i = 0; i + 2 < xyz.Length; i += 3)
                text.Append("v ").Append(Format(xyz[i])).Append(' ').Append(Format(xyz[i + 1])).Append(' ')
                    .Append(Format(xyz[i + 2])).Append('\n');
            return text.ToString();
        }

        public static void WritePositions(string path, float[] xyz) => File.WriteAllText(path, Positions(xyz), new UTF8Encoding(false));

        /// <summary><paramref name="normals"/>: 3 floats a vertex, as <c>vn</c> lines.</summary>
        public static string Normals(float[] normals)
        {
            var text = new StringBuilder(normals.Length * 12);
            for (var i = 0; i + 2 < normals.Length; i += 3)
                text.Append("vn ").Append(Format(normals[i])).Append(' ').Append(Format(normals[i + 1])).Append(' ')
                    .Append(Format(normals[i + 2])).Append('\n');
            return text.ToString();
        }

        /// <summary>A frame's positions and, unless <paramref name="normals"/> is null, its normals.</summary>
        public static void WriteFrame(string path, float[] xyz, float[] normals) =>
            File.WriteAllText(path, normals == null ? Positions(xyz) : Positions(xyz) + Normals(normals), new UTF8Encoding(false));

        static string Format(float value) => value.ToString("R", CultureInfo.InvariantCulture);
    }
}
