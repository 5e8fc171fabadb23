using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// Where a bake writes and what it names things (the seed's rule): a folder next to the source
    /// named after it; file names carry purpose and settings as suffixes. The prefab, data asset and
    /// materials keep one name across settings, so scenes and material tweaks stay linked.
    /// </summary>
    public static class OutputNames
    {
        /// <summary>Model name of a source asset: its file name without extension, made file-safe.</summary>
        public static string ModelName(string sourcePath) => FileNames.Sanitize(StripExtension(FileName(ToAssetPath(sourcePath))));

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
            folder + "/" + model + "_" + FileNames.Sanitize(materialName) + "_AnimMat.mat";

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
                var name = FileNames.Sanitize(string.IsNullOrEmpty(raw) ? "Default" : raw);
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

        static string FileName(string path) => path.Substring(path.LastIndexOf('/') + 1);

        static string StripExtension(string name)
        {
            var dot = name.LastIndexOf('.');
            return dot > 0 ? name.Substring(0, dot) : name;
        }
    }
}
