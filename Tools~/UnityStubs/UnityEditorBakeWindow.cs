// Test-only stubs of the editor members the bake window (Editor/BakeWindow.cs) uses beyond the
// material panel's: controls with a tooltip (GUIContent labels) and a repaint after a project change.
// Each member verified in UnityCsReference 2019.4.41f1 and 6000.0.22f1, both of which declare
// EditorWindow and EditorGUILayout partial.
using System;
using UnityEngine;

namespace UnityEditor
{
    // Editor/Mono/EditorWindow.cs (2019.4 :928, 6000 :1105)
    public partial class EditorWindow
    {
        public void Repaint() { throw new NotImplementedException(); }
    }

    // 2019.4: Editor/Mono/EditorGUI.cs (class EditorGUILayout: Toggle :7897, TextField :7968, FloatField :8146,
    // IntField :8304, IntSlider :8528); 6000: Editor/Mono/EditorGUILayout.cs (Toggle :199, TextField :270,
    // FloatField :448, IntField :606, IntSlider :841)
    public sealed partial class EditorGUILayout
    {
        public static bool Toggle(GUIContent label, bool value, params GUILayoutOption[] options) { throw new NotImplementedException(); }
        public static string TextField(GUIContent label, string text, params GUILayoutOption[] options) { throw new NotImplementedException(); }
        public static float FloatField(GUIContent label, float value, params GUILayoutOption[] options) { throw new NotImplementedException(); }
        public static int IntField(GUIContent label, int value, params GUILayoutOption[] options) { throw new NotImplementedException(); }
        public static int IntSlider(GUIContent label, int value, int leftValue, int rightValue, params GUILayoutOption[] options) { throw new NotImplementedException(); }
    }
}
