using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Keeps the shaders' clock running in edit mode, so baked prefabs animate in the Scene view and previews.</summary>
    [InitializeOnLoad]
    static class GPUAnimEditorClock
    {
        static GPUAnimEditorClock()
        {
            EditorApplication.update += Tick;
        }

        static void Tick()
        {
            if (!Application.isPlaying) GPUAnimClock.SetEditTime(EditorApplication.timeSinceStartup);
        }
    }
}
