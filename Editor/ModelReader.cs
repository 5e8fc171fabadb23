using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Reads the facts of a model or prefab asset the bake plan needs, without sampling it.</summary>
    static class ModelReader
    {
        const string PreviewClipPrefix = "__preview__";

        public static ModelSource Read(GameObject asset)
        {
            var path = AssetDatabase.GetAssetPath(asset);
            if (string.IsNullOrEmpty(path))
                throw new BakeException(asset.name, "is not an asset; pick a model or prefab in the Project window, not a scene object");
            var source = new ModelSource { Asset = asset, Facts = new ModelFacts { AssetPath = path, AssetGuid = AssetDatabase.AssetPathToGUID(path) } };
            var facts = source.Facts;
            foreach (var renderer in SkinnedRenderers(asset))
            {
                var mesh = renderer.sharedMesh;
                facts.SkinnedRenderers++;
                facts.SkinQualities.Add((int)renderer.quality);
                facts.VertexCount += mesh.vertexCount;
                var materials = renderer.sharedMaterials;
                for (var s = 0; s < mesh.subMeshCount && s < materials.Length; s++)
                {
                    facts.IndexCount += (int)mesh.GetIndexCount(s);
                    if (!source.Materials.Contains(materials[s]))
                    {
                        source.Materials.Add(materials[s]);
                        facts.Materials.Add(materials[s] != null ? materials[s].name : null);
                    }
                }
            }

            var animation = asset.GetComponentInChildren<Animation>(true);
            facts.HasAnimation = animation != null;
            var clips = animation != null ? new List<AnimationClip>(AnimationUtility.GetAnimationClips(animation.gameObject)) : ClipsInFile(path);
            foreach (var clip in clips)
            {
                if (clip == null || facts.Clips.Exists(c => c.Name == clip.name)) continue;
                facts.Clips.Add(new ClipChoice
                {
                    Name = clip.name,
                    Length = clip.length,
                    FrameRate = clip.frameRate,
                    Legacy = clip.legacy,
                    Loop = clip.isLooping || clip.wrapMode == WrapMode.Loop
                });
            }
            return source;
        }

        /// <summary>The skinned renderers that have a mesh, in hierarchy order: the order of the vertex ids.</summary>
        public static List<SkinnedMeshRenderer> SkinnedRenderers(GameObject root)
        {
            var renderers = new List<SkinnedMeshRenderer>();
            foreach (var renderer in root.GetComponentsInChildren<SkinnedMeshRenderer>(true))
                if (renderer.sharedMesh != null) renderers.Add(renderer);
            return renderers;
        }

        /// <summary>Clips stored in a model file, so the window can list a Generic model's clips and offer to normalize it.</summary>
        static List<AnimationClip> ClipsInFile(string path)
        {
            var clips = new List<AnimationClip>();
            foreach (var asset in AssetDatabase.LoadAllAssetRepresentationsAtPath(path))
            {
                var clip = asset as AnimationClip;
                if (clip != null && !clip.name.StartsWith(PreviewClipPrefix)) clips.Add(clip);
            }
            return clips;
        }
    }
}
