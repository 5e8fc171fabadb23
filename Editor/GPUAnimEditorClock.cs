using UnityEditor;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// Keeps the shaders' clock running in edit mode, and repaints the Scene views so baked prefabs
    /// animate there: the shaders move with <c>_GPUAnimTime</c>, but a Scene view draws only when
    /// something asks it to. The repaints run at a modest rate, only while a loaded scene holds a renderer
    /// drawn with a GPU animation material, and never in play mode (<see cref="SceneRepaintPolicy"/>).
    /// Which renderers the scenes hold is searched again after the hierarchy changes, not every update.
    /// </summary>
    [InitializeOnLoad]
    static class GPUAnimEditorClock
    {
        static readonly SceneRepaintPolicy Policy = new SceneRepaintPolicy();

        static GPUAnimEditorClock()
        {
            EditorApplication.update += Tick;
            EditorApplication.hierarchyChanged += Policy.HierarchyChanged;
        }

        static void Tick()
        {
            var now = EditorApplication.timeSinceStartup;
            var playing = Application.isPlaying;
            if (!playing) GPUAnimClock.SetEditTime(now);
            if (Application.isBatchMode) return;
            if (Policy.NeedsScan(now, playing)) Policy.Scanned(now, AnyLoadedSceneAnimated());
            if (Policy.ShouldRepaint(now, playing)) SceneView.RepaintAll();
        }

        /// <summary>Whether a loaded scene holds a renderer (active or not) drawn with a GPU animation material.</summary>
        static bool AnyLoadedSceneAnimated()
        {
            for (var i = 0; i < SceneManager.sceneCount; i++)
            {
                var scene = SceneManager.GetSceneAt(i);
                if (!scene.isLoaded) continue;
                foreach (var root in scene.GetRootGameObjects())
                    foreach (var renderer in root.GetComponentsInChildren<Renderer>(true))
                        if (IsAnimated(renderer)) return true;
            }
            return false;
        }

        /// <summary>Drawn with a material of the package's shaders (one that has the clip's time, as GPUAnimPlayer tells them).</summary>
        static bool IsAnimated(Renderer renderer)
        {
            foreach (var material in renderer.sharedMaterials)
                if (material != null && material.HasProperty(ShaderPropertyNames.AnimTime)) return true;
            return false;
        }
    }
}
