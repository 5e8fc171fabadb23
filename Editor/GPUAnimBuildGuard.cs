using System.Collections.Generic;
using UnityEditor;
using UnityEditor.Build;
using UnityEditor.Build.Reporting;

namespace GPUAnimBaker.Editor
{
    /// <summary>Fails a player build whose settings would corrupt the vertex ids of a baked mesh (see <see cref="BuildGuard"/>).</summary>
    sealed class GPUAnimBuildGuard : IPreprocessBuildWithReport
    {
        public int callbackOrder => 0;

        public void OnPreprocessBuild(BuildReport report)
        {
            var meshes = new List<BakedMeshRecord>();
            foreach (var guid in AssetDatabase.FindAssets("t:" + nameof(GPUAnimData)))
            {
                var path = AssetDatabase.GUIDToAssetPath(guid);
                var data = AssetDatabase.LoadAssetAtPath<GPUAnimData>(path);
                if (data != null && data.VertexCount > 0) meshes.Add(new BakedMeshRecord(path, data.VertexCount, data.Copies));
            }
            if (meshes.Count == 0) return;
            var problems = BuildGuard.Problems(PlayerMeshSettingsReader.Read(), meshes);
            if (problems.Count > 0)
                throw new BuildFailedException("GPU Anim Baker: the player settings would corrupt baked vertex ids:\n" +
                                               string.Join("\n", problems.ToArray()));
        }
    }
}
