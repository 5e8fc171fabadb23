using System.Text;

namespace GPUAnimBaker
{
    /// <summary>Names of what a bake writes: purpose and settings as suffixes.</summary>
    public static class FileNames
    {
        /// <summary>Replaces characters outside A-Z a-z 0-9 _ - . with '_' so a name is safe as a file name.</summary>
        public static string Sanitize(string name)
        {
            if (string.IsNullOrEmpty(name)) return "_";
            var builder = new StringBuilder(name.Length);
            foreach (var c in name)
            {
                var safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                           c == '_' || c == '-' || c == '.';
                builder.Append(safe ? c : '_');
            }
            var result = builder.ToString();
            // "." and ".." are not usable as names of their own.
            return result.Trim('.').Length == 0 ? result.Replace('.', '_') : result;
        }

        /// <summary>
        /// Map (texture) name: <c>model_clip_AnimMap_MODE</c> per clip, <c>model_Atlas_AnimMap_MODE</c> for the atlas.
        /// </summary>
        public static string MapName(string model, string clipOrNull, Precision precision) =>
            Sanitize(model) + "_" + (clipOrNull == null ? "Atlas" : Sanitize(clipOrNull)) + "_AnimMap_" +
            precision.ToFileToken();

        /// <summary>The files of a map set in a bundle: one, or high then low bytes for rgb24x2.</summary>
        public static string[] MapFiles(string mapName, Precision precision)
        {
            if (precision == Precision.Rgb24x2) return new[] { mapName + "_Hi.png", mapName + "_Lo.png" };
            return new[] { mapName + (precision == Precision.Half ? ".npy" : ".png") };
        }

        /// <summary>Bundle folder of a clip's reference frames.</summary>
        public static string ReferenceFolder(string clip) => "reference/" + Sanitize(clip);

        /// <summary>Reference frame file name inside <see cref="ReferenceFolder"/>.</summary>
        public static string ReferenceFrame(int frame) => frame.ToString("D4", System.Globalization.CultureInfo.InvariantCulture) + ".obj";
    }
}
