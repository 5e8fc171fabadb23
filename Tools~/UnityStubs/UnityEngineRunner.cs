// Test-only stubs of UnityEngine members the play-mode runner uses. Each member verified in
// UnityCsReference 2019.4.41f1 and 6000.0.22f1.
using System;

namespace UnityEngine
{
    // Runtime/Export/Application/Application.cs (2019.4 :276, 6000 :328)
    public partial class Application
    {
        public static event Action quitting { add { throw new NotImplementedException(); } remove { throw new NotImplementedException(); } }
    }

    // Runtime/Export/Resources/Resources.bindings.cs (2019.4 :41, 6000 :146)
    public sealed class Resources
    {
        public static T[] FindObjectsOfTypeAll<T>() where T : Object { throw new NotImplementedException(); }
    }
}
