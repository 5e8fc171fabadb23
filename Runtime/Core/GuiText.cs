using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>Languages of the package's editor panels.</summary>
    public enum GuiLanguage
    {
        English,
        ChineseSimplified
    }

    /// <summary>
    /// The labels of the material panel in English and Simplified Chinese (the seed's panel),
    /// and which language to show.
    /// </summary>
    public static class GuiText
    {
        static readonly Dictionary<string, string[]> Table = new Dictionary<string, string[]>
        {
            { "title", new[] { "GPU Animation Material", "GPU动画专用材质" } },
            { "language", new[] { "Language", "语言" } },
            { "playMode", new[] { "Play Mode", "播放模式" } },
            { "playMode.Loop", new[] { "Loop", "循环" } },
            { "playMode.Once", new[] { "Once", "单次" } },
            { "playMode.PingPong", new[] { "Ping-Pong", "往返" } },
            { "displayMode", new[] { "Display Mode", "表现模式" } },
            { "displayMode.Normal", new[] { "Normal", "普通动画" } },
            { "displayMode.Trail", new[] { "Continuous Trail", "连续动作残影" } },
            { "displayMode.TrailSkip", new[] { "Frame-Skipping Trail", "抽帧动作残影" } },
            { "displayMode.MotionBlur", new[] { "Motion Blur", "动态模糊" } },
            { "displayMode.TrailDrift", new[] { "Drifting Continuous Trail", "连续动作残影漂移" } },
            { "displayMode.TrailSkipDrift", new[] { "Drifting Frame-Skipping Trail", "抽帧动作残影漂移" } },
            { "blendMode", new[] { "Blend Mode", "混合模式" } },
            { "blendMode.Opaque", new[] { "Opaque", "不透明" } },
            { "blendMode.AlphaBlend", new[] { "Alpha Blend", "透明混合" } },
            { "blendMode.Additive", new[] { "Additive", "叠加" } },
            { "blendMode.Solid", new[] { "Solid (never fades)", "实体（不淡出）" } },
            { "channelMask", new[] { "Channel Mask", "通道遮罩" } },
            { "channelMask.RGBA", new[] { "RGBA", "RGBA" } },
            { "channelMask.RGB", new[] { "RGB", "RGB" } },
            { "channelMask.A", new[] { "Alpha", "仅Alpha" } },
            { "channelMask.None", new[] { "None", "无" } },
            { "renderQueue", new[] { "Render Queue", "渲染队列" } },
            { "colorTexture", new[] { "Color Texture", "颜色贴图" } },
            { "color", new[] { "Tint", "颜色" } },
            { "opacity", new[] { "Opacity", "不透明度" } },
            { "animMap", new[] { "Anim Map", "动画缓存图" } },
            { "animMapLow", new[] { "Anim Map (low bytes)", "动画缓存图(低位)" } },
            { "playSpeed", new[] { "Play Speed", "播放速度" } },
            { "samplerParams", new[] { "Sampler Params", "采样参数" } },
            { "samplerScale", new[] { "Sampler Scale", "采样缩放" } },
            { "editSamplerParams", new[] { "Edit (the baker sets these)", "编辑(由烘焙工具设置)" } },
            { "hardwareBlend", new[] { "Hardware Frame Blend", "硬件帧插值" } },
            { "copyCount", new[] { "Copies in Mesh", "残影数量" } },
            { "fadeStep", new[] { "Fade Step", "消隐步幅" } },
            { "animStep", new[] { "Anim Step", "动画步幅" } },
            { "offsetStep", new[] { "Offset Step", "位移步幅" } },
            { "showKeywords", new[] { "Show Keywords", "查看Keywords" } },
            { "defaultInspector", new[] { "Switch to Default Inspector", "切到默认界面" } },
            { "customInspector", new[] { "Switch to GPU Anim Panel", "切到GPU动画面板" } },
            { "noCopies", new[] { "The baked mesh holds no afterimage copies: rebake it with copies for this display mode.", "烘焙网格没有残影副本:请设置残影数量后重新烘焙。" } },
            { "repairKeywords", new[] { "Repair Keywords (one per group)", "修正Keywords(每组一个)" } },
        };

        public static IEnumerable<string> Keys => Table.Keys;

        /// <summary>The label for <paramref name="key"/>; the key itself when unknown, so a missing label shows.</summary>
        public static string Get(string key, GuiLanguage language) =>
            Table.TryGetValue(key, out var texts) ? texts[(int)language] : key;

        /// <summary>Labels of an enum's values, for a popup: key "prefix.Value".</summary>
        public static string[] Options<T>(string prefix, GuiLanguage language) where T : struct
        {
            var names = Enum.GetNames(typeof(T));
            var labels = new string[names.Length];
            for (var i = 0; i < names.Length; i++) labels[i] = Get(prefix + "." + names[i], language);
            return labels;
        }

        /// <summary>
        /// The language to show: the artist's choice ("English", "ChineseSimplified"), or with "Auto" or
        /// nothing the Editor's language (the SystemLanguage name Unity stores in the EditorPrefs key
        /// "Editor.kEditorLocale"): Chinese for any Chinese locale, English otherwise.
        /// </summary>
        public static GuiLanguage Resolve(string choice, string editorLocale)
        {
            if (choice == "English") return GuiLanguage.English;
            if (choice == "ChineseSimplified") return GuiLanguage.ChineseSimplified;
            return editorLocale != null && editorLocale.StartsWith("Chinese", StringComparison.Ordinal)
                ? GuiLanguage.ChineseSimplified
                : GuiLanguage.English;
        }
    }
}
