using System.Globalization;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>Names of what a bake writes: purpose and settings as suffixes.</summary>
    public static class FileNames
    {
        /// <summary>Longest file name, in UTF-8 bytes, that every file system the package meets accepts.</summary>
        public const int MaxFileNameBytes = 255;

        /// <summary>
        /// Replaces every character but letters and digits (of any script, with their combining marks)
        /// and <c>_ - .</c> with '_', so a name is safe as a file name: <c>跑步</c> stays <c>跑步</c>,
        /// <c>a/b</c> becomes <c>a_b</c>. A character outside the Basic Multilingual Plane counts as one.
        /// </summary>
        public static string Sanitize(string name)
        {
            if (string.IsNullOrEmpty(name)) return "_";
            var builder = new StringBuilder(name.Length);
            for (var i = 0; i < name.Length; i++)
            {
                var c = name[i];
                var pair = char.IsHighSurrogate(c) && i + 1 < name.Length && char.IsLowSurrogate(name[i + 1]);
                var safe = c == '_' || c == '-' || c == '.' || IsLetterOrDigit(CharUnicodeInfo.GetUnicodeCategory(name, i));
                if (safe) builder.Append(name, i, pair ? 2 : 1);
                else builder.Append('_');
                if (pair) i++;
            }
            var result = builder.ToString();
            // "." and ".." are not usable as names of their own.
            return result.Trim('.').Length == 0 ? result.Replace('.', '_') : result;
        }

        static bool IsLetterOrDigit(UnicodeCategory category)
        {
            switch (category)
            {
                case UnicodeCategory.UppercaseLetter:
                case UnicodeCategory.LowercaseLetter:
                case UnicodeCategory.TitlecaseLetter:
                case UnicodeCategory.ModifierLetter:
                case UnicodeCategory.OtherLetter:
                case UnicodeCategory.NonSpacingMark:
                case UnicodeCategory.SpacingCombiningMark:
                case UnicodeCategory.DecimalDigitNumber:
                    return true;
                default:
                    return false;
            }
        }

        /// <summary>Refuses a file name longer than <see cref="MaxFileNameBytes"/> UTF-8 bytes, naming <paramref name="subject"/>.</summary>
        public static void RequireShortEnough(string fileName, string subject)
        {
            var bytes = Encoding.UTF8.GetByteCount(fileName);
            if (bytes <= MaxFileNameBytes) return;
            throw new BakeException(subject,
                $"the file name '{fileName.Substring(0, 40)}…' would be {bytes} bytes long, more than the {MaxFileNameBytes} a file name " +
                "may have; shorten the model or clip name");
        }

        /// <summary>
        /// Map (texture) name: <c>model_clip_AnimMap_MODE</c> per clip, <c>model_Atlas_AnimMap_MODE</c> for the atlas
        /// (<c>model_Atlas2_AnimMap_MODE</c>, <c>Atlas3</c>, ... for the map sets an atlas continues in past the max height).
        /// </summary>
        public static string MapName(string model, string clipOrNull, Precision precision, string atlasPart = null) =>
            TextureName(model, clipOrNull, MapEncoding.Of(precision), atlasPart);

        /// <summary>
        /// The texture name of a stream: <c>..._AnimMap_MODE</c> for positions (the seed's name), <c>..._NormalMap_MODE</c>
        /// for normals, for example <c>Fox_Atlas_NormalMap_Oct24</c>.
        /// </summary>
        public static string TextureName(string model, string clipOrNull, MapEncoding encoding, string atlasPart = null) =>
            Sanitize(model) + "_" + (clipOrNull == null ? "Atlas" + atlasPart : Sanitize(clipOrNull)) +
            (encoding.Stream == StreamKind.Normal ? "_NormalMap_" : "_AnimMap_") + encoding.FileToken;

        /// <summary>The files of a map set's position texture in a bundle: one, or high then low bytes for rgb24x2.</summary>
        public static string[] MapFiles(string mapName, Precision precision) => TextureFiles(mapName, MapEncoding.Of(precision));

        /// <summary>The files of one stream's texture in a bundle.</summary>
        public static string[] TextureFiles(string textureName, MapEncoding encoding) =>
            System.Array.ConvertAll(encoding.FileSuffixes, suffix => textureName + suffix + encoding.FileExtension);

        /// <summary>Bundle folder of a clip's reference frames.</summary>
        public static string ReferenceFolder(string clip) => "reference/" + Sanitize(clip);

        /// <summary>Reference frame file name inside <see cref="ReferenceFolder"/>.</summary>
        public static string ReferenceFrame(int frame) => frame.ToString("D4", System.Globalization.CultureInfo.InvariantCulture) + ".obj";
    }
}
