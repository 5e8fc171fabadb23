// Test-only stubs of the editor members the preview window (Editor/GPUAnimPreviewWindow.cs), the prefab
// builder's preview scene (Editor/PrefabBuilder.cs) and the Scene-view repaint (Editor/GPUAnimEditorClock.cs)
// use. Each member verified in UnityCsReference 2019.4.41f1 and 6000.0.22f1 (same signature in both);
// the comment names the file that declares it in both tags, with its line in each. The engine-side
// members are in UnityEnginePreview.cs. EditorWindow.Repaint() is stubbed in UnityEditorBakeWindow.cs.
using System;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace UnityEditor
{
    // Editor/Mono/Inspector/PreviewRenderUtility.cs (public class PreviewRenderUtility; the two tags' public
    // members are the same): PreviewRenderUtility() 2019.4 :110, 6000 :111; camera :171, :174;
    // cameraFieldOfView :179, :182; ambientColor :185, :188; lights :190, :193; Cleanup :212, :215;
    // BeginPreview :230, :239; EndAndDrawPreview :368, :395; InstantiatePrefabInScene :409, :436; Render :491, :518.
    public class PreviewRenderUtility
    {
        public PreviewRenderUtility() { throw new NotImplementedException(); }
        public Camera camera { get { throw new NotImplementedException(); } }
        public float cameraFieldOfView { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public Color ambientColor { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public Light[] lights { get { throw new NotImplementedException(); } }
        public void Cleanup() { throw new NotImplementedException(); }
        public void BeginPreview(Rect r, GUIStyle previewBackground) { throw new NotImplementedException(); }
        public void EndAndDrawPreview(Rect r) { throw new NotImplementedException(); }
        public GameObject InstantiatePrefabInScene(GameObject prefab) { throw new NotImplementedException(); }
        public void Render(bool allowScriptableRenderPipeline = false, bool updatefov = true) { throw new NotImplementedException(); }
    }

    // Editor/Mono/EditorUtility.cs (CreateGameObjectWithHideFlags 2019.4 :298, 6000 :316)
    public partial class EditorUtility
    {
        public static GameObject CreateGameObjectWithHideFlags(string name, HideFlags flags, params Type[] components) { throw new NotImplementedException(); }
    }

    // Editor/Mono/EditorApplication.cs (hierarchyChanged 2019.4 :185, 6000 :230)
    public sealed partial class EditorApplication
    {
        public static event Action hierarchyChanged { add { throw new NotImplementedException(); } remove { throw new NotImplementedException(); } }
    }
}

namespace UnityEditor.SceneManagement
{
    // Editor/Mono/EditorSceneManager.bindings.cs (NewPreviewScene 2019.4 :73, 6000 :96; ClosePreviewScene
    // 2019.4 :94, 6000 :130)
    public sealed partial class EditorSceneManager
    {
        public static Scene NewPreviewScene() { throw new NotImplementedException(); }
        public static bool ClosePreviewScene(Scene scene) { throw new NotImplementedException(); }
    }
}
