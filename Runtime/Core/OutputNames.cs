using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>
    /// Where a bake writes and what it names things (the seed's rule): a folder next to the source
    /// named after it; file names carry purpose and settings as suffixes, the same in the project and
    /// in a bundle. The prefab, data asset and materials keep one name across settings, so scenes and
    /// material tweaks stay linked.
    /// </summary>
    internal static class OutputNames
    {
        /// <summary>Model name of a source asset: its file name without extension, made file-safe.</summary>
        public static string ModelName(string sourcePath) => Sanitize(StripExtension(FileName(ToAssetPath(sourcePath))));

        /// <summary>
        /// The output folder of <paramref name="sourcePath"/>: next to it, named after it
        /// (<c>Assets/Models/Fox.fbx</c> gives <c>Assets/Models/Fox</c>). Sources outside Assets are refused:
        /// packages are read-only.
        /// </summary>
        public static string Folder(string sourcePath)
        {
            var path = ToAssetPath(sourcePath);
            if (!IsUnderAssets(path))
                throw new BakeException(sourcePath,
                    "is not under Assets/, and a bake writes next to its source; packages are read-only. " +
                    "Copy the model into Assets/ and bake the copy");
            var slash = path.LastIndexOf('/');
            return path.Substring(0, slash + 1) + ModelName(path);
        }

        public static string MapAsset(string folder, string mapFile) => folder + "/" + StripExtension(mapFile) + ".asset";

        /// <summary><c>Fox_AnimMesh.asset</c>, or <c>Fox_AnimMesh_3Copies.asset</c> for an afterimage trail of 3 copies.</summary>
        public static string Mesh(string folder, string model, int copies) =>
            folder + "/" + model + "_AnimMesh" + (copies > 1 ? "_" + copies + "Copies" : "") + ".asset";

        public static string Material(string folder, string model, string materialName) =>
            folder + "/" + model + "_" + Sanitize(materialName) + "_AnimMat.mat";

        public static string Data(string folder, string model) => folder + "/" + model + "_AnimData.asset";

        public static string Prefab(string folder, string model) => folder + "/" + model + "_GPUAnim.prefab";

        /// <summary>
        /// Every asset of a bake, in write order: maps, mesh, materials, data, prefab. Material names
        /// that would collide (ignoring case) get a number: <c>Body</c>, <c>Body_2</c>.
        /// </summary>
        public static List<OutputAsset> All(string sourcePath, LayoutPlan layout, int copies, IList<string> materialNames)
        {
            var folder = Folder(sourcePath);
            var model = ModelName(sourcePath);
            var assets = new List<OutputAsset>();
            for (var m = 0; m < layout.Maps.Length; m++)
                for (var f = 0; f < layout.Maps[m].Files.Length; f++)
                    assets.Add(new OutputAsset(OutputKind.Map, MapAsset(folder, layout.Maps[m].Files[f]), m, f));
            assets.Add(new OutputAsset(OutputKind.Mesh, Mesh(folder, model, copies)));
            var names = UniqueNames(materialNames);
            for (var i = 0; i < names.Count; i++)
                assets.Add(new OutputAsset(OutputKind.Material, Material(folder, model, names[i]), i));
            assets.Add(new OutputAsset(OutputKind.Data, Data(folder, model)));
            assets.Add(new OutputAsset(OutputKind.Prefab, Prefab(folder, model)));
            return assets;
        }

        /// <summary>File-safe names, numbered where two would be the same ignoring case; a missing name becomes <c>Default</c>.</summary>
        public static List<string> UniqueNames(IList<string> names)
        {
            var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            var result = new List<string>();
            foreach (var raw in names)
            {
                var name = Sanitize(string.IsNullOrEmpty(raw) ? "Default" : raw);
                var unique = name;
                for (var n = 2; !seen.Add(unique); n++) unique = name + "_" + n;
                result.Add(unique);
            }
            return result;
        }

        /// <summary>Forward slashes, no trailing slash.</summary>
        public static string ToAssetPath(string path) => (path ?? "").Replace('\\', '/').TrimEnd('/');

        public static bool IsUnderAssets(string path)
        {
            var p = ToAssetPath(path);
            return p.StartsWith("Assets/", StringComparison.Ordinal) && p.Length > "Assets/".Length;
        }

        /// <summary>
        /// Whether an absolute <paramref name="path"/> lies outside the project's Assets folder
        /// (<paramref name="projectRoot"/> is the folder that holds Assets/).
        /// </summary>
        public static bool IsOutsideAssets(string projectRoot, string path)
        {
            var assets = ToAssetPath(System.IO.Path.GetFullPath(System.IO.Path.Combine(projectRoot, "Assets")));
            var full = ToAssetPath(System.IO.Path.GetFullPath(path));
            return !(string.Equals(full, assets, StringComparison.OrdinalIgnoreCase) ||
                     full.StartsWith(assets + "/", StringComparison.OrdinalIgnoreCase));
        }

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

        static string FileName(string path) => path.Substring(path.LastIndexOf('/') + 1);

        static string StripExtension(string name)
        {
            var dot = name.LastIndexOf('.');
            return dot > 0 ? name.Substring(0, dot) : name;
        }
    }
}
