// Test-only stubs of the engine members the editor panels' language choice uses (GPUAnimShaderGUI,
// BakeWindow). Each member verified in UnityCsReference 2019.4.41f1 and 6000.0.22f1.
using System;

namespace UnityEngine
{
    // Runtime/Export/Application/Application.bindings.cs (2019.4 :416, 6000 :446)
    public partial class Application
    {
        public static SystemLanguage systemLanguage { get { throw new NotImplementedException(); } }
    }

    // Runtime/Export/BaseClass.cs (2019.4 :139, 6000 :160). Only the values both tags give the same
    // number: 6000 inserts Hindi = 42 and moves Unknown to 43, and Hugarian (18) is obsolete.
    public enum SystemLanguage
    {
        Afrikaans = 0,
        Arabic = 1,
        Basque = 2,
        Belarusian = 3,
        Bulgarian = 4,
        Catalan = 5,
        Chinese = 6,
        Czech = 7,
        Danish = 8,
        Dutch = 9,
        English = 10,
        Estonian = 11,
        Faroese = 12,
        Finnish = 13,
        French = 14,
        German = 15,
        Greek = 16,
        Hebrew = 17,
        Hungarian = 18,
        Icelandic = 19,
        Indonesian = 20,
        Italian = 21,
        Japanese = 22,
        Korean = 23,
        Latvian = 24,
        Lithuanian = 25,
        Norwegian = 26,
        Polish = 27,
        Portuguese = 28,
        Romanian = 29,
        Russian = 30,
        SerboCroatian = 31,
        Slovak = 32,
        Slovenian = 33,
        Spanish = 34,
        Swedish = 35,
        Thai = 36,
        Turkish = 37,
        Ukrainian = 38,
        Vietnamese = 39,
        ChineseSimplified = 40,
        ChineseTraditional = 41
    }
}
