// Test-only stubs for the build guard and the Read/Write flag of baked assets. Each member verified
// in UnityCsReference 2019.4.41f1 and 6000.0.22f1 (same signature in both); the comment names the
// file that declares it in both tags.
using System;

namespace UnityEditor
{
    // Editor/Mono/EditorBuildSettings.bindings.cs (class EditorBuildSettingsScene : IComparable; enabled, path, CompareTo)
    public class EditorBuildSettingsScene : IComparable
    {
        public bool enabled { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public string path { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
        public int CompareTo(object obj) { throw new NotImplementedException(); }
    }

    // Editor/Mono/EditorBuildSettings.bindings.cs (public partial class EditorBuildSettings : UnityEngine.Object; static scenes)
    public partial class EditorBuildSettings : UnityEngine.Object
    {
        public static EditorBuildSettingsScene[] scenes { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
    }

    // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs (extern GetAllAssetPaths(),
    // extern GetDependencies(string[], bool), GetDependencies(string, bool))
    public sealed partial class AssetDatabase
    {
        public static string[] GetAllAssetPaths() { throw new NotImplementedException(); }
        public static string[] GetDependencies(string[] pathNames, bool recursive) { throw new NotImplementedException(); }
        public static string[] GetDependencies(string pathName, bool recursive) { throw new NotImplementedException(); }
    }

    // Editor/Mono/SerializedObject.bindings.cs (public extern bool ApplyModifiedPropertiesWithoutUndo())
    public partial class SerializedObject
    {
        public bool ApplyModifiedPropertiesWithoutUndo() { throw new NotImplementedException(); }
    }

    // Editor/Mono/SerializedProperty.bindings.cs (public bool boolValue { get; set; })
    public partial class SerializedProperty
    {
        public bool boolValue { get { throw new NotImplementedException(); } set { throw new NotImplementedException(); } }
    }
}
