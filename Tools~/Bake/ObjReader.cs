using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;

namespace GPUAnimBaker.Offline
{
    /// <summary>Reads the vertex positions (`v` lines) of a Wavefront OBJ file, in file order.</summary>
    static class ObjReader
    {
        public static float[] ReadPositions(string path)
        {
            var xyz = new List<float>();
            var lineNumber = 0;
            foreach (var line in File.ReadLines(path))
            {
                lineNumber++;
                if (line.Length < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
                var parts = line.Split((char[])null, StringSplitOptions.RemoveEmptyEntries);
                if (parts.Length < 4)
                    throw new BakeException($"{path}:{lineNumber}", "a 'v' line needs three coordinates");
                for (var axis = 1; axis <= 3; axis++)
                    xyz.Add(ParseCoordinate(parts[axis], path, lineNumber));
            }
            if (xyz.Count == 0) throw new BakeException(path, "the file has no vertices ('v' lines); is it an OBJ frame?");
            return xyz.ToArray();
        }

        static float ParseCoordinate(string text, string path, int line)
        {
            if (float.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out var value)) return value;
            // Non-finite values are read as such, so the baker can say which vertex is not finite.
            switch (text.ToLowerInvariant())
            {
                case "nan": case "-nan": case "+nan": return float.NaN;
                case "inf": case "+inf": case "infinity": return float.PositiveInfinity;
                case "-inf": case "-infinity": return float.NegativeInfinity;
            }
            throw new BakeException($"{path}:{line}", $"cannot read the coordinate '{text}' as a number");
        }
    }
}
