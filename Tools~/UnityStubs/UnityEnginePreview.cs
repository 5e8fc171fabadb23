// Test-only stubs of the engine members the preview window (Editor/GPUAnimPreviewWindow.cs), the prefab
// builder's preview scene (Editor/PrefabBuilder.cs) and the Scene-view repaint (Editor/GPUAnimEditorClock.cs)
// use. Each member verified in UnityCsReference 2019.4.41f1 and 6000.0.22f1 (same signature in both);
// the comment names the file that declares it in both tags, with its line in each. The editor-side
// members are in UnityEditorPreview.cs (that file name goes into the UnityEditor stub assembly).
using System;

namespace UnityEngine.SceneManagement
{
    // Runtime/Export/SceneManager/SceneManager.bindings.cs (public partial class SceneManager; sceneCount
    // 2019.4 :27, 6000 :55; GetSceneAt 2019.4 :61, 6000 :99; MoveGameObjectToScene 2019.4 :100, 6000 :138)
    public partial class SceneManager
    {
        public static int sceneCount { get { throw new NotImplementedException(); } }
        public static Scene GetSceneAt(int index) { throw new NotImplementedException(); }
        public static void MoveGameObjectToScene(GameObject go, Scene scene) { throw new NotImplementedException(); }
    }

    // Runtime/Export/SceneManager/Scene.cs (IsValid 2019.4 :35, 6000 :38; isLoaded 2019.4 :51, 6000 :54)
    public partial struct Scene
    {
        public bool IsValid() { throw new NotImplementedException(); }
        public bool isLoaded { get { throw new NotImplementedException(); } }
    }
}

namespace UnityEngine
{
    // Runtime/Export/Camera/Camera.bindings.cs (nearClipPlane 2019.4 :30, 6000 :54; farClipPlane 2019.4 :31, 6000 :55)
    public sealed partial class Camera
    {
        public float nearClipPlane { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public float farClipPlane { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
    }

    // Runtime/Export/Graphics/Light.bindings.cs (public sealed partial class Light : Behaviour; 2019.4 :17, 6000 :18):
    // only the type, as PreviewRenderUtility.lights gives it.
    public sealed partial class Light : Behaviour
    {
    }

    // Runtime/Export/Graphics/GraphicsRenderers.bindings.cs (bounds 2019.4 :31 get only, 6000 :35 get and set)
    public partial class Renderer
    {
        public Bounds bounds { get { throw new NotImplementedException(); } }
    }

    // Runtime/Export/Math/Quaternion.cs (operator* 2019.4 :79, 6000 :87)
    public partial struct Quaternion
    {
        public static Quaternion operator *(Quaternion lhs, Quaternion rhs) { throw new NotImplementedException(); }
    }

    // Runtime/Export/Geometry/Rect.cs (width 2019.4 :88, 6000 :110; height 2019.4 :90, 6000 :116)
    public partial struct Rect
    {
        public float width { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public float height { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
    }

    // Modules/IMGUI/GUILayout.cs (ExpandWidth 2019.4 :468, 6000 :473; ExpandHeight 2019.4 :470, 6000 :475)
    public partial class GUILayout
    {
        public static GUILayoutOption ExpandWidth(bool expand) { throw new NotImplementedException(); }
        public static GUILayoutOption ExpandHeight(bool expand) { throw new NotImplementedException(); }
    }

    // Modules/IMGUI/GUILayoutUtility.cs (public partial class GUILayoutUtility; GetRect 2019.4 :443, 6000 :497)
    public partial class GUILayoutUtility
    {
        public static Rect GetRect(float minWidth, float maxWidth, float minHeight, float maxHeight, params GUILayoutOption[] options) { throw new NotImplementedException(); }
    }

    // Modules/IMGUI/Event.cs (public sealed partial class Event; current 2019.4 :114, 6000 :121) and
    // Modules/IMGUI/Event.bindings.cs (type 2019.4 :27, 6000 :43)
    public sealed partial class Event
    {
        public static Event current { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public EventType type { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
    }

    // Modules/IMGUI/EventEnums.cs (the values the package reads: Repaint = 7, Layout = 8 in both tags)
    public enum EventType
    {
        Repaint = 7,
        Layout = 8
    }
}
