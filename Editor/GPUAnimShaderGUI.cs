using System;
using System.Linq;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// The material panel of the GPU Anim Baker shaders (the seed's panel), in English or Simplified
    /// Chinese. It sets every keyword and render state through <see cref="MaterialSetup"/>, on every
    /// selected material at once, so artists never type a keyword or a sampler param.
    /// </summary>
    public sealed class GPUAnimShaderGUI : ShaderGUI
    {
        const string LanguageKey = "GPUAnimBaker.Language";
        static readonly string[] LanguageChoices = { "Auto", "English", "ChineseSimplified" };
        static readonly string[] LanguageLabels = { "Auto / 自动", "English", "简体中文" };
        static bool defaultInspector;
        static bool showKeywords;
        static bool editSamplerParams;

        GuiLanguage language;

        string T(string key) => GuiText.Get(key, language);

        /// <summary>
        /// The language of the package's panels (this one and the bake window): the Language popup's
        /// choice, shared through EditorPrefs, or with Auto the Editor's language as Unity decides it:
        /// its Preferences choice ("Editor.kEditorLocale"), which Unity defaults to the system's language.
        /// </summary>
        internal static GuiLanguage CurrentLanguage() =>
            GuiText.Resolve(EditorPrefs.GetString(LanguageKey, "Auto"), EditorPrefs.GetString("Editor.kEditorLocale", ""),
                Application.systemLanguage.ToString());

        /// <summary>Draws the Language popup; returns the language to show, the new one when it changed.</summary>
        internal static GuiLanguage LanguageField()
        {
            var choice = EditorPrefs.GetString(LanguageKey, "Auto");
            var language = CurrentLanguage();
            var chosen = EditorGUILayout.Popup(GuiText.Get("language", language), Math.Max(0, Array.IndexOf(LanguageChoices, choice)), LanguageLabels);
            if (LanguageChoices[chosen] == choice) return language;
            EditorPrefs.SetString(LanguageKey, LanguageChoices[chosen]);
            return CurrentLanguage();
        }

        public override void OnGUI(MaterialEditor materialEditor, MaterialProperty[] properties)
        {
            var materials = materialEditor.targets.OfType<Material>().ToArray();
            if (materials.Length == 0) return;
            language = LanguageField();

            if (defaultInspector)
            {
                if (GUILayout.Button(T("customInspector"))) defaultInspector = false;
                materialEditor.PropertiesDefaultGUI(properties);
                return;
            }

            EditorGUILayout.LabelField(T("title"), EditorStyles.boldLabel);
            DrawLighting(materialEditor, materials);
            DrawModes(materialEditor, materials);
            DrawColor(materialEditor, materials, properties);
            DrawAnimation(materialEditor, materials, properties);
            DrawAfterimage(materialEditor, materials, properties);
            DrawButtons(materialEditor, materials);
        }

        /// <summary>Lit or unlit: switches each package material to its pipeline's other shader, keeping every setting.</summary>
        void DrawLighting(MaterialEditor editor, Material[] materials)
        {
            if (!materials.All(m => ShaderNames.IsPackageShader(m.shader.name))) return;
            var lit = ShaderNames.IsLit(materials[0].shader.name);
            var picked = Popup(T("lighting"), lit ? 1 : 0, materials.Any(m => ShaderNames.IsLit(m.shader.name) != lit),
                GuiText.Options<ShaderLighting>("lighting", language));
            if (picked < 0) return;
            editor.RegisterPropertyChangeUndo("GPU Anim material lighting");
            foreach (var material in materials)
            {
                var target = Shader.Find(ShaderNames.WithLighting(material.shader.name, picked == (int)ShaderLighting.Lit));
                if (target == null || target == material.shader) continue;
                var settings = GPUAnimMaterials.ReadSettings(material);
                material.shader = target;
                settings.NormalMap = NormalMapRule.Applies(material.HasProperty(ShaderPropertyNames.BumpMap),
                    material.HasProperty(ShaderPropertyNames.BumpMap) && material.GetTexture(ShaderPropertyNames.BumpMap) != null,
                    material.HasProperty(ShaderPropertyNames.AnimNormalMap) && material.GetTexture(ShaderPropertyNames.AnimNormalMap) != null);
                GPUAnimMaterials.ApplySettings(material, settings);
            }
        }

        void DrawModes(MaterialEditor editor, Material[] materials)
        {
            var all = materials.Select(GPUAnimMaterials.ReadSettings).ToArray();
            var first = all[0];
            // Each control shows a mixed value and changes only its own setting on every material.
            var play = Popup(T("playMode"), (int)first.PlayMode, all.Any(a => a.PlayMode != first.PlayMode),
                GuiText.Options<AnimPlayMode>("playMode", language));
            if (play >= 0) Change(editor, materials, s => s.PlayMode = (AnimPlayMode)play);
            var display = Popup(T("displayMode"), (int)first.DisplayMode, all.Any(a => a.DisplayMode != first.DisplayMode),
                GuiText.Options<AnimDisplayMode>("displayMode", language));
            if (display >= 0) Change(editor, materials, s => s.DisplayMode = (AnimDisplayMode)display);
            var blend = Popup(T("blendMode"), (int)first.BlendMode, all.Any(a => a.BlendMode != first.BlendMode),
                GuiText.Options<AnimBlendMode>("blendMode", language));
            if (blend >= 0) Change(editor, materials, s => s.BlendMode = (AnimBlendMode)blend);
            var masks = (ChannelMask[])Enum.GetValues(typeof(ChannelMask));
            var mask = Popup(T("channelMask"), Math.Max(0, Array.IndexOf(masks, first.ChannelMask)), all.Any(a => a.ChannelMask != first.ChannelMask),
                GuiText.Options<ChannelMask>("channelMask", language));
            if (mask >= 0) Change(editor, materials, s => s.ChannelMask = masks[mask]);

            // The blend mode's queue stays automatic until a queue is typed in.
            var shownQueue = MaterialSetup.Apply(first).RenderQueue;
            EditorGUI.showMixedValue = all.Any(a => MaterialSetup.Apply(a).RenderQueue != shownQueue);
            EditorGUI.BeginChangeCheck();
            var queue = EditorGUILayout.IntField(T("renderQueue"), shownQueue);
            EditorGUI.showMixedValue = false;
            if (EditorGUI.EndChangeCheck()) Change(editor, materials, s => s.RenderQueue = queue);
            editor.EnableInstancingField();
        }

        /// <summary>A popup; returns the picked index when it changed, else -1.</summary>
        static int Popup(string label, int index, bool mixed, string[] options)
        {
            EditorGUI.showMixedValue = mixed;
            EditorGUI.BeginChangeCheck();
            var picked = EditorGUILayout.Popup(label, index, options);
            EditorGUI.showMixedValue = false;
            return EditorGUI.EndChangeCheck() ? picked : -1;
        }

        /// <summary>Changes one setting on every material, keeping the rest of each (its precision above all: the bake decided it).</summary>
        static void Change(MaterialEditor editor, Material[] materials, Action<MaterialSettings> change)
        {
            editor.RegisterPropertyChangeUndo("GPU Anim material settings");
            foreach (var material in materials)
            {
                var settings = GPUAnimMaterials.ReadSettings(material);
                change(settings);
                GPUAnimMaterials.ApplySettings(material, settings);
            }
        }

        void DrawColor(MaterialEditor editor, Material[] materials, MaterialProperty[] properties)
        {
            var mainTex = FindProperty("_MainTex", properties, true);
            var color = FindProperty("_Color", properties, true);
            editor.TexturePropertySingleLine(new GUIContent(T("colorTexture")), mainTex);
            EditorGUI.showMixedValue = color.hasMixedValue;
            EditorGUI.BeginChangeCheck();
            var tint = EditorGUILayout.ColorField(T("color"), color.colorValue);
            var opacity = EditorGUILayout.Slider(T("opacity"), color.colorValue.a, 0f, 1f);
            if (EditorGUI.EndChangeCheck()) color.colorValue = new Color(tint.r, tint.g, tint.b, opacity);
            EditorGUI.showMixedValue = false;
            editor.TextureScaleOffsetProperty(mainTex);
            var animNormals = FindProperty(ShaderPropertyNames.AnimNormalMap, properties, false);
            if (animNormals == null) return;
            // Lit shaders: the baked normals, and the artist's normal map turned with them.
            if (!animNormals.hasMixedValue && animNormals.textureValue == null) EditorGUILayout.HelpBox(T("noAnimNormals"), MessageType.Warning);
            var bump = FindProperty(ShaderPropertyNames.BumpMap, properties, true);
            editor.TexturePropertySingleLine(new GUIContent(T("normalMap"), T("normalMapNeeds")), bump, FindProperty(ShaderPropertyNames.BumpScale, properties, true));
            foreach (var material in materials)
            {
                var settings = GPUAnimMaterials.ReadSettings(material);
                var wanted = NormalMapRule.Applies(true, material.GetTexture(ShaderPropertyNames.BumpMap) != null,
                    material.GetTexture(ShaderPropertyNames.AnimNormalMap) != null);
                if (settings.NormalMap == wanted) continue;
                settings.NormalMap = wanted;
                GPUAnimMaterials.ApplySettings(material, settings);
            }
        }

        void DrawAnimation(MaterialEditor editor, Material[] materials, MaterialProperty[] properties)
        {
            var animMap = FindProperty(ShaderPropertyNames.AnimMap, properties, true);
            editor.TexturePropertySingleLine(new GUIContent(T("animMap")), animMap);
            if (GPUAnimMaterials.ReadSettings(materials[0]).Precision == Precision.Rgb24x2)
                editor.TexturePropertySingleLine(new GUIContent(T("animMapLow")), FindProperty(ShaderPropertyNames.AnimMapLow, properties, true));

            var time = FindProperty(ShaderPropertyNames.AnimTime, properties, true);
            EditorGUI.showMixedValue = time.hasMixedValue;
            EditorGUI.BeginChangeCheck();
            var speed = EditorGUILayout.FloatField(T("playSpeed"), time.vectorValue.z);
            if (EditorGUI.EndChangeCheck())
            {
                var v = time.vectorValue;
                time.vectorValue = new Vector4(v.x, v.y, speed, v.w);
            }
            EditorGUI.showMixedValue = false;
            Toggle(FindProperty(ShaderPropertyNames.HardwareBlend, properties, true), T("hardwareBlend"));

            // Read-only by default: the baker sets them, and a typo breaks the decode.
            editSamplerParams = EditorGUILayout.Toggle(T("editSamplerParams"), editSamplerParams);
            EditorGUI.BeginDisabledGroup(!editSamplerParams);
            Vector(FindProperty(ShaderPropertyNames.SamplerParams, properties, true), T("samplerParams"));
            Vector(FindProperty(ShaderPropertyNames.SamplerScale, properties, true), T("samplerScale"));
            EditorGUI.EndDisabledGroup();
        }

        void DrawAfterimage(MaterialEditor editor, Material[] materials, MaterialProperty[] properties)
        {
            var display = GPUAnimMaterials.ReadSettings(materials[0]).DisplayMode;
            if (!MaterialSetup.HasCopies(display)) return;
            var copies = FindProperty(ShaderPropertyNames.CopyCount, properties, true);
            EditorGUI.BeginDisabledGroup(true);
            EditorGUILayout.FloatField(T("copyCount"), copies.floatValue);
            EditorGUI.EndDisabledGroup();
            if (copies.floatValue < 2f) EditorGUILayout.HelpBox(T("noCopies"), MessageType.Warning);
            Float(FindProperty(ShaderPropertyNames.FadeStep, properties, true), T("fadeStep"));
            Float(FindProperty(ShaderPropertyNames.AnimStep, properties, true), T("animStep"));
            if (MaterialSetup.Drifts(display)) Vector(FindProperty(ShaderPropertyNames.OffsetStep, properties, true), T("offsetStep"));
        }

        void DrawButtons(MaterialEditor editor, Material[] materials)
        {
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button(T("showKeywords"))) showKeywords = !showKeywords;
            if (GUILayout.Button(T("defaultInspector"))) defaultInspector = true;
            EditorGUILayout.EndHorizontal();
            if (!showKeywords) return;
            var inconsistent = false;
            foreach (var material in materials)
            {
                EditorGUILayout.LabelField(material.name + ": " + string.Join(" ", material.shaderKeywords));
                inconsistent |= !MaterialSetup.IsConsistent(material.shaderKeywords);
            }
            if (inconsistent && GUILayout.Button(T("repairKeywords")))
                Change(editor, materials, s => { });
        }

        static void Float(MaterialProperty property, string label)
        {
            EditorGUI.showMixedValue = property.hasMixedValue;
            EditorGUI.BeginChangeCheck();
            var value = EditorGUILayout.FloatField(label, property.floatValue);
            if (EditorGUI.EndChangeCheck()) property.floatValue = value;
            EditorGUI.showMixedValue = false;
        }

        static void Toggle(MaterialProperty property, string label)
        {
            EditorGUI.showMixedValue = property.hasMixedValue;
            EditorGUI.BeginChangeCheck();
            var value = EditorGUILayout.Toggle(label, property.floatValue > 0.5f);
            if (EditorGUI.EndChangeCheck()) property.floatValue = value ? 1f : 0f;
            EditorGUI.showMixedValue = false;
        }

        static void Vector(MaterialProperty property, string label)
        {
            EditorGUI.showMixedValue = property.hasMixedValue;
            EditorGUI.BeginChangeCheck();
            var value = EditorGUILayout.Vector4Field(label, property.vectorValue);
            if (EditorGUI.EndChangeCheck()) property.vectorValue = value;
            EditorGUI.showMixedValue = false;
        }
    }
}
