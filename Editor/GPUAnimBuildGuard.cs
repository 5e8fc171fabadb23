using System;
using System.Collections;
using System.Collections.Generic;
using System.Reflection;
using UnityEditor;
using UnityEditor.Build;
using UnityEditor.Build.Reporting;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Fails a player build whose settings would corrupt the vertex ids of a baked mesh the build
    /// contains (the rules are <see cref="BuildGuard"/>'s). The build's contents: the enabled scenes of
    /// the Build Settings, every asset in a Resources folder, and the entries of the Addressables
    /// groups where that package is installed, each with its dependencies.
    /// </summary>
    sealed class GPUAnimBuildGuard : IPreprocessBuildWithReport
    {
        public int callbackOrder => 0;

        public void OnPreprocessBuild(BuildReport report)
        {
            var project = ProjectBakes();
            if (project.Count == 0) return;
            var build = BuildPaths();
            FindRenderers(build, project);
            // Only the materials drawn with a baked mesh matter: load those the build holds.
            var packageMaterials = new HashSet<string>();
            var looked = new HashSet<string>();
            foreach (var baked in project)
                foreach (var path in baked.MaterialPaths)
                    if (build.Contains(path) && looked.Add(path) && IsPackageMaterial(AssetDatabase.LoadAssetAtPath<Material>(path)))
                        packageMaterials.Add(path);
            var meshes = BuildGuard.MeshesInBuild(project, build, packageMaterials);
            if (meshes.Count == 0) return;
            var problems = BuildGuard.Problems(PlayerMeshSettingsReader.Read(), meshes);
            if (problems.Count > 0)
                throw new BuildFailedException("GPU Anim Baker: the player settings would corrupt baked vertex ids:\n" +
                                               string.Join("\n", problems.ToArray()));
        }

        static bool IsPackageMaterial(Material material) =>
            material != null && BuildGuard.IsPackageMaterial(material.shader != null ? material.shader.name : "",
                material.HasProperty(ShaderPropertyNames.AnimTime));

        /// <summary>Every bake in the project: its data, mesh, the mesh's Read/Write flag and the bake's materials.</summary>
        static List<BakedAssets> ProjectBakes()
        {
            var bakes = new List<BakedAssets>();
            foreach (var guid in AssetDatabase.FindAssets("t:" + nameof(GPUAnimData)))
            {
                var path = AssetDatabase.GUIDToAssetPath(guid);
                var data = AssetDatabase.LoadAssetAtPath<GPUAnimData>(path);
                if (data == null || data.VertexCount <= 0 || data.Mesh == null) continue;
                var baked = new BakedAssets
                {
                    DataPath = path,
                    MeshPath = AssetDatabase.GetAssetPath(data.Mesh),
                    VertexCount = data.VertexCount,
                    Copies = data.Copies,
                    MeshReadable = ReadWriteFlag.Get(data.Mesh) ?? false
                };
                foreach (var material in data.Materials)
                    if (material != null) baked.MaterialPaths.Add(AssetDatabase.GetAssetPath(material));
                bakes.Add(baked);
            }
            return bakes;
        }

        /// <summary>The build's assets: the roots (scenes, Resources, Addressables) and all they depend on.</summary>
        static HashSet<string> BuildPaths()
        {
            var roots = new List<string>();
            foreach (var scene in EditorBuildSettings.scenes)
                if (scene != null && scene.enabled && BuildContent.IsAssetPath(scene.path)) roots.Add(scene.path);
            foreach (var path in AssetDatabase.GetAllAssetPaths())
                if (BuildContent.IsInResourcesFolder(path) && !AssetDatabase.IsValidFolder(path)) roots.Add(path);
            roots.AddRange(AddressableEntries());
            var build = new HashSet<string>(roots);
            if (roots.Count > 0) build.UnionWith(AssetDatabase.GetDependencies(roots.ToArray(), true));
            return build;
        }

        /// <summary>
        /// Adds to each bake the materials of the renderers that draw its mesh in the build's prefabs
        /// (a user's own prefab may draw the baked mesh with other materials). Scenes are not opened:
        /// their renderers count through the bake's own materials.
        /// </summary>
        static void FindRenderers(HashSet<string> build, List<BakedAssets> project)
        {
            var byMesh = new Dictionary<string, List<BakedAssets>>();
            foreach (var baked in project)
            {
                if (!build.Contains(baked.MeshPath)) continue;
                if (!byMesh.TryGetValue(baked.MeshPath, out var list)) byMesh[baked.MeshPath] = list = new List<BakedAssets>();
                list.Add(baked);
            }
            if (byMesh.Count == 0) return;
            foreach (var path in build)
            {
                if (!path.EndsWith(".prefab", StringComparison.OrdinalIgnoreCase) || !DrawsAny(path, byMesh)) continue;
                var root = AssetDatabase.LoadAssetAtPath<GameObject>(path);
                if (root == null) continue;
                foreach (var filter in root.GetComponentsInChildren<MeshFilter>(true))
                {
                    var mesh = filter.sharedMesh;
                    var renderer = filter.GetComponent<Renderer>();
                    if (mesh == null || renderer == null || !byMesh.TryGetValue(AssetDatabase.GetAssetPath(mesh), out var bakes)) continue;
                    foreach (var material in renderer.sharedMaterials)
                        if (material != null)
                            foreach (var baked in bakes) baked.MaterialPaths.Add(AssetDatabase.GetAssetPath(material));
                }
            }
        }

        static bool DrawsAny(string prefabPath, Dictionary<string, List<BakedAssets>> byMesh)
        {
            foreach (var dependency in AssetDatabase.GetDependencies(prefabPath, true))
                if (byMesh.ContainsKey(dependency)) return true;
            return false;
        }

        const string AddressablesSettingsType = "UnityEditor.AddressableAssets.AddressableAssetSettingsDefaultObject";

        /// <summary>
        /// The asset paths of every Addressables group entry (a folder entry gives the assets in it), read
        /// by reflection so the package needs no compile-time reference to com.unity.addressables:
        /// AddressableAssetSettingsDefaultObject.Settings.groups[].entries[].AssetPath. Every group counts,
        /// whether or not it is built with the player (the safe side). Empty when the package is absent;
        /// when its API cannot be read, logs that Addressables content was not checked.
        /// </summary>
        static List<string> AddressableEntries()
        {
            var paths = new List<string>();
            var type = FindType(AddressablesSettingsType);
            if (type == null) return paths;
            try
            {
                var settings = type.GetProperty("Settings", BindingFlags.Public | BindingFlags.Static)?.GetValue(null, null);
                if (settings == null) return paths;
                var groups = settings.GetType().GetProperty("groups")?.GetValue(settings, null) as IEnumerable;
                if (groups == null) throw new MissingMemberException("AddressableAssetSettings", "groups");
                foreach (var group in groups)
                {
                    if (group == null) continue;
                    var entries = group.GetType().GetProperty("entries")?.GetValue(group, null) as IEnumerable;
                    if (entries == null) continue;
                    foreach (var entry in entries)
                    {
                        var path = entry?.GetType().GetProperty("AssetPath")?.GetValue(entry, null) as string;
                        if (!BuildContent.IsAssetPath(path)) continue;
                        if (!AssetDatabase.IsValidFolder(path)) paths.Add(path);
                        else
                            foreach (var guid in AssetDatabase.FindAssets("", new[] { path }))
                            {
                                var inside = AssetDatabase.GUIDToAssetPath(guid);
                                if (!AssetDatabase.IsValidFolder(inside)) paths.Add(inside);
                            }
                    }
                }
            }
            catch (Exception e)
            {
                Debug.LogWarning("GPU Anim Baker: could not read the Addressables groups (" + e.Message + "); the build guard " +
                                 "checked the scenes and Resources only, not baked meshes that only Addressables content holds");
            }
            return paths;
        }

        static Type FindType(string fullName)
        {
            foreach (var assembly in AppDomain.CurrentDomain.GetAssemblies())
            {
                var type = assembly.GetType(fullName, false);
                if (type != null) return type;
            }
            return null;
        }
    }
}
