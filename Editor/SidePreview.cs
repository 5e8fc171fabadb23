using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// What a bake calls with Preview after bake on: shows the source and the baked prefab side by side in
    /// the GPU Anim Preview window (<see cref="GPUAnimPreviewWindow"/>), which draws them in a preview
    /// scene of its own. The open scenes are neither saved, replaced nor dirtied, and the selection stays.
    /// </summary>
    static class SidePreview
    {
        /// <summary>Opens (or refreshes) the preview window. Always true: there is no save prompt to cancel any more.</summary>
        public static bool Open(GameObject source, GameObject baked, GPUAnimData data)
        {
            GPUAnimPreviewWindow.Open(source, baked, data);
            return true;
        }
    }
}
