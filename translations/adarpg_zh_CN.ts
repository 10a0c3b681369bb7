<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>adarpg::widgets::AffordanceTrainingDialog</name>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="108"/>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="228"/>
        <source>Weights file</source>
        <translation>权重文件</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="109"/>
        <source>Weights (*.pt);;All files (*)</source>
        <translation>权重 (*.pt);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="113"/>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="228"/>
        <source>Part set folder</source>
        <translation>部件集文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="130"/>
        <source>training on %1 clouds, %2 steps</source>
        <translation>在 %1 个点云上训练，共 %2 步</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="135"/>
        <source>step %1 of %2, loss %3</source>
        <translation>第 %1/%2 步，损失 %3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="139"/>
        <source>epoch %1 of %2 done, mean loss %3</source>
        <translation>第 %1/%2 轮完成，平均损失 %3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="143"/>
        <source>trained in %1 s; weights written to %2</source>
        <translation>训练用时 %1 秒；权重已写入 %2</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="147"/>
        <source>cancelled; the weights file was left as it was</source>
        <translation>已取消；权重文件保持原样</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="150"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="160"/>
        <source>not started</source>
        <translation>未开始</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="206"/>
        <source>cancelling at the trainer&apos;s next report…</source>
        <translation>将在训练器下一次报告时取消…</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="227"/>
        <source>Train affordance model</source>
        <translation>训练可供性模型</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="228"/>
        <source>Views per part</source>
        <translation>每个部件的视角数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="229"/>
        <source>Whole-object baseline</source>
        <translation>整体物体基线</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="229"/>
        <source>Epochs</source>
        <translation>轮数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="229"/>
        <source>Batch</source>
        <translation>批大小</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="230"/>
        <source>Points per cloud</source>
        <translation>每个点云的点数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="230"/>
        <source>Learning rate</source>
        <translation>学习率</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="230"/>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="230"/>
        <source>Threads</source>
        <translation>线程数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="234"/>
        <source>empty: generate the part set (as &apos;adarpg affordance generate&apos;)</source>
        <translation>留空：生成部件集（同 &apos;adarpg affordance generate&apos;）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="235"/>
        <source>Replaced only when training finishes; a cancelled run leaves it as it was.</source>
        <translation>仅在训练完成时替换；取消的训练不会改动它。</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="236"/>
        <source>train on parts on their object bodies</source>
        <translation>在带物体本体的部件上训练</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="237"/>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="238"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="239"/>
        <source>&amp;Start</source>
        <translation>开始(&amp;S)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="240"/>
        <source>&amp;Cancel training</source>
        <translation>取消训练(&amp;C)</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AffordanceTrainingJob</name>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="57"/>
        <source>a training is already running</source>
        <translation>已有训练在运行</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="58"/>
        <source>no weights file was given</source>
        <translation>未指定权重文件</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="61"/>
        <source>epochs, batch and threads must be positive, views not negative and the learning rate above 0</source>
        <translation>轮数、批大小和线程数必须为正，视角数不能为负，学习率必须大于 0</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="102"/>
        <source>reading the part set %1</source>
        <translation>正在读取部件集 %1</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="106"/>
        <source>generating the part set (%1 views a part)</source>
        <translation>正在生成部件集（每个部件 %1 个视角）</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="119"/>
        <source>training</source>
        <translation>训练中</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="150"/>
        <source>cannot move the trained weights into place at %1</source>
        <translation>无法将训练好的权重移动到 %1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AffordanceView</name>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="204"/>
        <source>threshold %1</source>
        <translation>阈值 %1</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="205"/>
        <source>affordance</source>
        <translation>可供性</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="364"/>
        <source>point %1 at %2 m (not scored yet)</source>
        <translation>点 %1，位于 %2 m（尚未评分）</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="366"/>
        <source>point %1: score %2 at %3 m, %4 the threshold</source>
        <translation>点 %1：得分 %2，位于 %3 m，%4阈值</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="369"/>
        <source>above</source>
        <translation>高于</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="369"/>
        <source>below</source>
        <translation>低于</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="381"/>
        <source>No part cloud yet: it appears after the lift stage.</source>
        <translation>尚无部件点云：它在提升阶段之后出现。</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="384"/>
        <source>%1 part points, %2 scene points. Drag to orbit, Shift+drag to pan, wheel to zoom, click a point to read its score.</source>
        <translation>%1 个部件点，%2 个场景点。拖动旋转，Shift+拖动平移，滚轮缩放，单击一个点查看其得分。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::BenchmarkPanel</name>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="35"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="35"/>
        <source>Episodes</source>
        <translation>回合数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="35"/>
        <source>Successes</source>
        <translation>成功数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="35"/>
        <source>Success rate</source>
        <translation>成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Std over repeats</source>
        <translation>重复组间标准差</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Median wall (s)</source>
        <translation>墙钟时间中位数（秒）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Failures</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="42"/>
        <source>Success rate per task</source>
        <translation>各任务成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="60"/>
        <source>%1: %2 episodes per task, %3 workers, %4 s wall, variant %5</source>
        <translation>%1：每个任务 %2 个回合，%3 个工作进程，墙钟 %4 秒，变体 %5</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="73"/>
        <source>The result names no configuration.</source>
        <translation>该结果未注明配置。</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="81"/>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="106"/>
        <source>success rate</source>
        <translation>成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="116"/>
        <source>cannot read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::BenchmarkReaction</name>
    <message>
        <location filename="../widgets/reactions/BenchmarkReaction.cpp" line="18"/>
        <source>Open benchmark result</source>
        <translation>打开基准测试结果</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/BenchmarkReaction.cpp" line="19"/>
        <source>Benchmark results (*.json);;All files (*)</source>
        <translation>基准测试结果 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/BenchmarkReaction.cpp" line="39"/>
        <source>Benchmark: %1</source>
        <translation>基准测试：%1</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/BenchmarkReaction.cpp" line="45"/>
        <source>Open &amp;benchmark result…</source>
        <translation>打开基准测试结果(&amp;B)…</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::BenchmarkRunDialog</name>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="88"/>
        <source>Save benchmark result</source>
        <translation>保存基准测试结果</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="89"/>
        <source>Benchmark results (*.json);;All files (*)</source>
        <translation>基准测试结果 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="104"/>
        <source>%1 of %2 episodes done; last: %3 seed %4, %5</source>
        <translation>已完成 %1/%2 个回合；最近一个：%3 种子 %4，%5</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="109"/>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="109"/>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="128"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="115"/>
        <source>finished: %1 episodes in %2 s</source>
        <translation>已完成：%1 个回合，用时 %2 秒</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="121"/>
        <source>cancelled: the workers were stopped; the table is partial, %1 of %2 episodes</source>
        <translation>已取消：工作进程已停止；表格为部分结果，%1/%2 个回合</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="135"/>
        <source>not started</source>
        <translation>未开始</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="168"/>
        <source>failed: no task is checked</source>
        <translation>失败：未勾选任何任务</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="169"/>
        <source>no task is checked</source>
        <translation>未勾选任何任务</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="175"/>
        <source>running %1 episodes on %2 workers…</source>
        <translation>正在用 %2 个工作进程运行 %1 个回合…</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="182"/>
        <source>cancelling: stopping the workers…</source>
        <translation>正在取消：停止工作进程…</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="189"/>
        <source>running (%1 of %2 episodes)</source>
        <translation>运行中（%1/%2 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="190"/>
        <source>partial result, cancelled (%1 of %2 episodes)</source>
        <translation>部分结果，已取消（%1/%2 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="191"/>
        <source>finished (%1 episodes)</source>
        <translation>已完成（%1 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="199"/>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="203"/>
        <source>partial result (%1 of %2 episodes) saved to %3</source>
        <translation>部分结果（%1/%2 个回合）已保存到 %3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="207"/>
        <source>result saved to %1</source>
        <translation>结果已保存到 %1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="228"/>
        <source>Run benchmark</source>
        <translation>运行基准测试</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="229"/>
        <source>Tasks</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="229"/>
        <source>Episodes per task</source>
        <translation>每个任务的回合数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="229"/>
        <source>Workers</source>
        <translation>工作进程数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="229"/>
        <source>Variant</source>
        <translation>变体</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="229"/>
        <source>Grounder</source>
        <translation>定位器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="230"/>
        <source>Timeout per episode (s)</source>
        <translation>每回合超时（秒）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="234"/>
        <source>Episode processes at a time (adarpg bench --workers)</source>
        <translation>同时运行的回合进程数（adarpg bench --workers）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="235"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="236"/>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="237"/>
        <source>&amp;Save result…</source>
        <translation>保存结果(&amp;S)…</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::BenchmarkRunJob</name>
    <message>
        <location filename="../widgets/session/BenchmarkRunJob.cpp" line="45"/>
        <source>a benchmark is already running</source>
        <translation>已有基准测试在运行</translation>
    </message>
    <message>
        <location filename="../widgets/session/BenchmarkRunJob.cpp" line="47"/>
        <source>the number of workers must be positive</source>
        <translation>工作进程数必须为正</translation>
    </message>
    <message>
        <location filename="../widgets/session/BenchmarkRunJob.cpp" line="49"/>
        <source>the adarpg binary that runs the episodes was not found: %1</source>
        <translation>未找到运行回合的 adarpg 程序：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/BenchmarkRunJob.cpp" line="139"/>
        <source>every episode failed the same way: %1</source>
        <translation>所有回合以同样方式失败：%1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::CameraPanel</name>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="51"/>
        <source>RGB</source>
        <translation>RGB</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="52"/>
        <source>Show the colour image (1)</source>
        <translation>显示彩色图像 (1)</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="53"/>
        <source>Depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="54"/>
        <source>Show the depth image, colour-mapped; a grey checkerboard marks pixels without depth (2)</source>
        <translation>显示伪彩色深度图像；灰色棋盘格表示没有深度的像素 (2)</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::CameraView</name>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="158"/>
        <source>No camera image yet.
Start a new episode and step through the capture stage.</source>
        <translation>尚无相机图像。
请开始新回合并单步通过采集阶段。</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="189"/>
        <source>No depth in this frame</source>
        <translation>此帧没有深度</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="196"/>
        <source>%1 m</source>
        <translation>%1 米</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="197"/>
        <source>no depth</source>
        <translation>无深度</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::DescriptionPanel</name>
    <message>
        <location filename="../widgets/panels/DescriptionPanel.cpp" line="32"/>
        <source>The reasoner&apos;s description of the part to act on appears here after the describe stage. Edit it and apply to ground another part.</source>
        <translation>描述阶段之后，推理器对待操作部件的描述显示在这里。可编辑后应用，以定位另一个部件。</translation>
    </message>
    <message>
        <location filename="../widgets/panels/DescriptionPanel.cpp" line="34"/>
        <source>Apply and re-ground</source>
        <translation>应用并重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/panels/DescriptionPanel.cpp" line="35"/>
        <source>Use this text as the grounding prompt; the next step grounds it again</source>
        <translation>将此文本用作定位提示；下一步将重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/panels/DescriptionPanel.cpp" line="50"/>
        <source>Nothing grounded yet for this prompt.</source>
        <translation>此提示尚未定位到任何部件。</translation>
    </message>
    <message>
        <location filename="../widgets/panels/DescriptionPanel.cpp" line="46"/>
        <source>Grounded as &quot;%1&quot; (score %2).</source>
        <translation>定位为“%1”（得分 %2）。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeMoment</name>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="78"/>
        <source>Call %1, line %2: %3 returned %4 in %5 ms</source>
        <translation>第 %1 次调用，第 %2 行：%3 返回 %4，用时 %5 毫秒</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="86"/>
        <source>Showing the part &quot;%1&quot; grounded at line %2%3</source>
        <translation>显示第 %2 行定位的部件“%1”%3</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="89"/>
        <source>: %1</source>
        <translation>：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="91"/>
        <source>Showing the episode&apos;s capture, mask and cloud</source>
        <translation>显示本回合的采集图像、掩码和点云</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeSession</name>
    <message>
        <location filename="../widgets/session/EpisodeSession.cpp" line="169"/>
        <location filename="../widgets/session/EpisodeSession.cpp" line="181"/>
        <source>there is no episode to re-run</source>
        <translation>没有可重新运行的回合</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeStatusBar</name>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="16"/>
        <source>variant: %1</source>
        <translation>变体：%1</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="63"/>
        <source>No episode</source>
        <translation>无回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="66"/>
        <source>%1, seed %2: not judged yet</source>
        <translation>%1，种子 %2：尚未判定</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="70"/>
        <source>Simulator verdict: %1, %2 %3 (needs &gt; %4)</source>
        <translation>仿真器判定：%1，%2 %3（需要 &gt; %4）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="71"/>
        <source>SUCCESS</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="71"/>
        <source>FAILURE</source>
        <translation>失败</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeToolBar</name>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="61"/>
        <source>Episode</source>
        <translation>回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="62"/>
        <source>Task </source>
        <translation>任务 </translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="63"/>
        <source>The task of the next episode</source>
        <translation>下一回合的任务</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="64"/>
        <source>  Seed </source>
        <translation>  种子 </translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="65"/>
        <source>The seed of the next episode&apos;s scene and policy randomness</source>
        <translation>下一回合场景与策略随机性的种子</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="67"/>
        <source>New episode</source>
        <translation>新回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="68"/>
        <source>Build the scene of the chosen task and seed (%1)</source>
        <translation>按所选任务和种子构建场景（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="69"/>
        <source>Step</source>
        <translation>单步</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="73"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="74"/>
        <source>Stop running after the current stage (%1)</source>
        <translation>在当前阶段之后停止运行（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="75"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="76"/>
        <source>Cancel the running stage now; Step then judges the episode (%1)</source>
        <translation>立即取消正在运行的阶段；随后单步将评判该回合（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="77"/>
        <source>Reset</source>
        <translation>重置</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="78"/>
        <source>Start the chosen task and seed again from the first stage (%1)</source>
        <translation>从第一阶段重新开始所选任务和种子（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="71"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="70"/>
        <source>Run the next stage, or the next skill call while the policy executes (Space or F10)</source>
        <translation>运行下一阶段；策略执行时运行下一次技能调用（空格或 F10）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeToolBar.cpp" line="72"/>
        <source>Run the remaining stages (F5)</source>
        <translation>运行其余阶段（F5）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeWorker</name>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="42"/>
        <source>re-running %1, seed %2 in a fresh scene</source>
        <translation>正在全新场景中重新运行 %1，种子 %2</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="91"/>
        <source>could not start a %1 episode (seed %2): %3</source>
        <translation>无法开始 %1 回合（种子 %2）：%3</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="110"/>
        <source>no episode is open; start a new episode first</source>
        <translation>没有打开的回合；请先开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="124"/>
        <source>unexpected failure: %1</source>
        <translation>意外故障：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="142"/>
        <source>the episode has finished; start a new one</source>
        <translation>回合已结束；请开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="159"/>
        <source>stopped by the operator</source>
        <translation>已被操作员停止</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="159"/>
        <source>paused by the operator</source>
        <translation>已被操作员暂停</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="166"/>
        <source>description replaced; the next step grounds it</source>
        <translation>描述已替换；下一步将重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="179"/>
        <source>policy code replaced; it runs at the execute stage</source>
        <translation>策略代码已替换；将在执行阶段运行</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="205"/>
        <source>box replaced by the operator&apos;s; segmenting it again</source>
        <translation>边界框已替换为操作员绘制的框；正在重新分割</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LanguageMenu</name>
    <message>
        <location filename="../widgets/window/LanguageMenu.cpp" line="88"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LogPanel</name>
    <message>
        <location filename="../widgets/panels/LogPanel.cpp" line="26"/>
        <source>%1  error in %2: %3</source>
        <translation>%1  %2 出错：%3</translation>
    </message>
    <message>
        <location filename="../widgets/panels/LogPanel.cpp" line="27"/>
        <source>%1  %2: %3</source>
        <translation>%1  %2：%3</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LossChart</name>
    <message>
        <location filename="../widgets/panels/LossChart.cpp" line="49"/>
        <source>step loss</source>
        <translation>单步损失</translation>
    </message>
    <message>
        <location filename="../widgets/panels/LossChart.cpp" line="50"/>
        <source>epoch mean</source>
        <translation>轮次均值</translation>
    </message>
    <message>
        <location filename="../widgets/panels/LossChart.cpp" line="51"/>
        <source>optimiser step</source>
        <translation>优化步</translation>
    </message>
    <message>
        <location filename="../widgets/panels/LossChart.cpp" line="52"/>
        <source>BCE loss</source>
        <translation>BCE 损失</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="208"/>
        <source>AdaRPG Console</source>
        <translation>AdaRPG 控制台</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="214"/>
        <source>&amp;Episode</source>
        <translation>回合(&amp;E)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="220"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="215"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="229"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="130"/>
        <source>Choose a task and a seed, then start a new episode.</source>
        <translation>选择任务和种子，然后开始新回合。</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="209"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="216"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="217"/>
        <source>&amp;Train affordance model…</source>
        <translation>训练可供性模型(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="218"/>
        <source>Run &amp;benchmark…</source>
        <translation>运行基准测试(&amp;B)…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="219"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="221"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="223"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="224"/>
        <source>Reasoning</source>
        <translation>推理</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="225"/>
        <source>Affordance 3D</source>
        <translation>三维可供性</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="226"/>
        <source>Policy editor</source>
        <translation>策略编辑器</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="227"/>
        <source>Scene</source>
        <translation>场景</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="228"/>
        <source>Timeline</source>
        <translation>时间线</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="237"/>
        <source>train</source>
        <translation>训练</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="237"/>
        <source>affordance weights written to %1</source>
        <translation>可供性权重已写入 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="36"/>
        <source>episode</source>
        <translation>回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="36"/>
        <source>started %1, seed %2: &quot;%3&quot;</source>
        <translation>已开始 %1，种子 %2：“%3”</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="44"/>
        <source>Running %1…</source>
        <translation>正在运行 %1…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="47"/>
        <source>Finished %1</source>
        <translation>已完成 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="52"/>
        <source>line %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="64"/>
        <source>Line %1: %2 waits. Step (Space) runs it, Run (F5) runs the rest.</source>
        <translation>第 %1 行：%2 等待中。单步（空格）运行它，运行（F5）运行其余部分。</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="75"/>
        <source>settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="75"/>
        <source>new episodes use the new settings</source>
        <translation>新回合将使用新的设置</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="78"/>
        <source>Making the backends…</source>
        <translation>正在创建后端…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="87"/>
        <location filename="../widgets/window/MainWindowSession.cpp" line="90"/>
        <source>record</source>
        <translation>记录</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="87"/>
        <source>opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="90"/>
        <source>saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="130"/>
        <source>Error in %1: %2</source>
        <translation>%1 出错：%2</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="147"/>
        <source>Showing the episode after the %1 stage (a new stage or a click on a skill call shows another moment)</source>
        <translation>显示 %1 阶段之后的回合（新的阶段或点击技能调用会显示另一时刻）</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="94"/>
        <source>judge</source>
        <translation>判定</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="94"/>
        <source>the simulator judges the episode a %1</source>
        <translation>仿真器判定本回合为%1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="95"/>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="95"/>
        <source>failure</source>
        <translation>失败</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::NewEpisodeDialog</name>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="18"/>
        <source>New episode</source>
        <translation>新回合</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="26"/>
        <source>full and no-prompt score the part with the affordance model; no-affordance grasps the part&apos;s centre</source>
        <translation>full 与 no-prompt 用可供性模型为部件评分；no-affordance 抓取部件中心</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="30"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="31"/>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="32"/>
        <source>Reasoner</source>
        <translation>推理器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="33"/>
        <source>Grounder and segmenter</source>
        <translation>定位器与分割器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="34"/>
        <source>Variant</source>
        <translation>变体</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/NewEpisodeDialog.cpp" line="35"/>
        <source>The backends chosen here become the settings for later episodes; endpoints and model files are in Settings.</source>
        <translation>此处选择的后端将成为之后回合的设置；端点和模型文件在“设置”中。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::NewEpisodeReaction</name>
    <message>
        <location filename="../widgets/reactions/NewEpisodeReaction.cpp" line="34"/>
        <source>New episode with &amp;backends…</source>
        <translation>选择后端新建回合(&amp;B)…</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/NewEpisodeReaction.cpp" line="35"/>
        <source>Choose the task, seed, reasoner, grounder and variant of a new episode</source>
        <translation>为新回合选择任务、种子、推理器、定位器和变体</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::PolicyEditor</name>
    <message>
        <location filename="../widgets/panels/PolicyEditor.cpp" line="67"/>
        <source>The policy code appears here after the plan stage.</source>
        <translation>规划阶段之后，策略代码显示在这里。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::PolicyPanel</name>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="38"/>
        <source>Apply code</source>
        <translation>应用代码</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="39"/>
        <source>Run this code at the execute stage instead of the generated plan</source>
        <translation>在执行阶段运行此代码，而非生成的规划</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="40"/>
        <source>Revert to generated</source>
        <translation>恢复为生成的代码</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="41"/>
        <source>Put the code the reasoner wrote back in the editor (Ctrl+Z undoes it)</source>
        <translation>将推理器编写的代码放回编辑器（Ctrl+Z 可撤销）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="43"/>
        <source>From a policy file</source>
        <translation>来自策略文件</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="44"/>
        <source>Edited by the operator</source>
        <translation>由操作员编辑</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="46"/>
        <source>Written by the %1 reasoner</source>
        <translation>由 %1 推理器编写</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="47"/>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::ReasoningPanel</name>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="77"/>
        <source>Part description (edit, then apply to ground it again)</source>
        <translation>部件描述（编辑后应用以重新定位）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="81"/>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="87"/>
        <source>not run</source>
        <translation>未运行</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="81"/>
        <source>%1 ms</source>
        <translation>%1 毫秒</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="87"/>
        <source>%1 (no reasoner call)</source>
        <translation>%1（未调用推理器）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="89"/>
        <source> (model %1)</source>
        <translation>（模型 %1）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="93"/>
        <source>%1 prompt + %2 completion tokens</source>
        <translation>%1 个提示词元 + %2 个补全词元</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="95"/>
        <source>offline, no tokens</source>
        <translation>离线，无词元</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="95"/>
        <source>no token counts in the reply</source>
        <translation>回复中没有词元计数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="97"/>
        <source>answer in %1 ms</source>
        <translation>%1 毫秒内回答</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="98"/>
        <source>stage %1</source>
        <translation>阶段 %1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="99"/>
        <source>%1: %2, %3</source>
        <translation>%1：%2，%3</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="101"/>
        <source>&lt;b&gt;Describe&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;Plan&lt;/b&gt; %2&lt;br&gt;&lt;b&gt;Grounder&lt;/b&gt; %3 &amp;mdash; %4&lt;br&gt;&lt;b&gt;Code from&lt;/b&gt; %5</source>
        <translation>&lt;b&gt;描述&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;规划&lt;/b&gt; %2&lt;br&gt;&lt;b&gt;定位器&lt;/b&gt; %3 &amp;mdash; %4&lt;br&gt;&lt;b&gt;代码来源&lt;/b&gt; %5</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="112"/>
        <source>Sent to the reasoner (describe):
%1</source>
        <translation>发送给推理器（描述）：
%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="115"/>
        <source>Sent to the reasoner (plan):
%1</source>
        <translation>发送给推理器（规划）：
%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="108"/>
        <source>Instruction: %1</source>
        <translation>指令：%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="76"/>
        <source>Instruction and prompts sent</source>
        <translation>指令与已发送的提示</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="110"/>
        <source>Sent to the grounder: %1</source>
        <translation>发送给定位器：%1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::RecordFolderReaction</name>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="40"/>
        <source>Open episode folder</source>
        <translation>打开回合文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="31"/>
        <source>Save episode folder</source>
        <translation>保存回合文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="63"/>
        <source>%1 was not opened: wait until the running work is done</source>
        <translation>未打开 %1：请等待正在进行的工作完成</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="90"/>
        <source>there is no episode to save</source>
        <translation>没有可保存的回合</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="120"/>
        <source>&amp;Open episode folder…</source>
        <translation>打开回合文件夹(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="121"/>
        <source>&amp;Save episode folder…</source>
        <translation>保存回合文件夹(&amp;S)…</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::RerunReaction</name>
    <message>
        <location filename="../widgets/reactions/RerunReaction.cpp" line="31"/>
        <source>Re-run from selected stage</source>
        <translation>从所选阶段重新运行</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RerunReaction.cpp" line="32"/>
        <source>Run the episode again in a fresh scene from the stage selected in the timeline; earlier stages keep their recorded results</source>
        <translation>在全新场景中从时间线所选阶段重新运行本回合；之前的阶段沿用已记录的结果</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SceneView</name>
    <message>
        <location filename="../widgets/views/SceneView.cpp" line="168"/>
        <source>No scene yet: start a new episode.</source>
        <translation>尚无场景：请开始新回合。</translation>
    </message>
    <message>
        <location filename="../widgets/views/SceneView.cpp" line="170"/>
        <source>Simulated time %1 s, %2 shapes. Drag to orbit, Shift+drag to pan, wheel to zoom.</source>
        <translation>仿真时间 %1 秒，%2 个形状。拖动旋转，Shift+拖动平移，滚轮缩放。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SettingsDialog</name>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="37"/>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="39"/>
        <source>Backends</source>
        <translation>后端</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="45"/>
        <source>python3 on PATH</source>
        <translation>PATH 中的 python3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="46"/>
        <source>Reasoner</source>
        <translation>推理器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="47"/>
        <source>Grounder and segmenter</source>
        <translation>定位器与分割器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="48"/>
        <source>Policy sandbox interpreter</source>
        <translation>策略沙箱解释器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="50"/>
        <source>full and no-prompt score the part with the affordance model; no-affordance grasps the part&apos;s centre</source>
        <translation>full 与 no-prompt 用可供性模型为部件评分；no-affordance 抓取部件中心</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="52"/>
        <source>Variant</source>
        <translation>变体</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="55"/>
        <source>$ADARPG_GROUNDER_URL</source>
        <translation>$ADARPG_GROUNDER_URL</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="56"/>
        <source>Grounded-SAM server (grounder http)</source>
        <translation>Grounded-SAM 服务器（定位器 http）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="58"/>
        <source>Model files (grounder torchscript; variants full and no-prompt)</source>
        <translation>模型文件（定位器 torchscript；变体 full 与 no-prompt）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="74"/>
        <source>Box threshold</source>
        <translation>框阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="75"/>
        <source>Text threshold</source>
        <translation>文本阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="77"/>
        <source>the embedded weights</source>
        <translation>内嵌权重</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="80"/>
        <source>Language model (reasoner openai)</source>
        <translation>语言模型（推理器 openai）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="84"/>
        <source>$OPENAI_BASE_URL, else https://api.openai.com/v1</source>
        <translation>$OPENAI_BASE_URL，否则为 https://api.openai.com/v1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="87"/>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="90"/>
        <source>Endpoint</source>
        <translation>端点</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="91"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="92"/>
        <source>Timeout per attempt</source>
        <translation>每次尝试的超时</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="93"/>
        <source>Replies</source>
        <translation>回复</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="94"/>
        <source>Reply store folder</source>
        <translation>回复存储文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="96"/>
        <source>the embedded prompts</source>
        <translation>内置提示词</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="97"/>
        <source>Prompt folder</source>
        <translation>提示词文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="101"/>
        <source>API key</source>
        <translation>API 密钥</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="103"/>
        <source>Skills</source>
        <translation>技能</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="107"/>
        <source> cm</source>
        <translation> 厘米</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="108"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="109"/>
        <source>Affordance score threshold</source>
        <translation>可供性得分阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="110"/>
        <source>Fraction of a step that counts as success</source>
        <translation>计为成功所需的步长比例</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="111"/>
        <source>Push, pull and move step</source>
        <translation>推、拉与移动步长</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="112"/>
        <source>Rotation step</source>
        <translation>旋转步长</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="131"/>
        <source>New episodes use these settings; the open one keeps its own.</source>
        <translation>新回合使用这些设置；已打开的回合保留其自身设置。</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="157"/>
        <source>OPENAI_API_KEY is not set in the environment (needed for remote servers only)</source>
        <translation>环境中未设置 OPENAI_API_KEY（仅远程服务器需要）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="158"/>
        <source>OPENAI_API_KEY is set in the environment; it is never stored</source>
        <translation>环境中已设置 OPENAI_API_KEY；它从不被保存</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="62"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="89"/>
        <source>SAM encoder</source>
        <translation>SAM 编码器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="65"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="90"/>
        <source>SAM decoder</source>
        <translation>SAM 解码器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="68"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="91"/>
        <source>GroundingDINO</source>
        <translation>GroundingDINO</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="71"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="92"/>
        <source>BERT vocabulary</source>
        <translation>BERT 词表</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="78"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="93"/>
        <source>Part affordance weights</source>
        <translation>部件可供性权重</translation>
    </message>
    <message>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="102"/>
        <source>%1 file %2 does not exist</source>
        <translation>%1 文件 %2 不存在</translation>
    </message>
    <message>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="104"/>
        <source>%1 file %2 is not a readable file</source>
        <translation>%1 文件 %2 不是可读文件</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SettingsReaction</name>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="45"/>
        <source>S&amp;ettings…</source>
        <translation>设置(&amp;E)…</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="66"/>
        <source>%1; the setting is kept</source>
        <translation>%1；该设置已保留</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="83"/>
        <source>%1: %2; new episodes keep the backends they had</source>
        <translation>%1：%2；新回合沿用原有后端</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="86"/>
        <source>%1; new episodes keep the backends they had</source>
        <translation>%1；新回合沿用原有后端</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::ShortcutsDialog</name>
    <message>
        <location filename="../widgets/dialogs/ShortcutsDialog.cpp" line="15"/>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/ShortcutsDialog.cpp" line="18"/>
        <source>Action</source>
        <translation>操作</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/ShortcutsDialog.cpp" line="18"/>
        <source>Keys</source>
        <translation>按键</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SkillCallsPanel</name>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>Line</source>
        <translation>行</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>Skill</source>
        <translation>技能</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>Arguments</source>
        <translation>参数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="19"/>
        <source>Note</source>
        <translation>说明</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::StageListPanel</name>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="66"/>
        <source>Stage</source>
        <translation>阶段</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="66"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="66"/>
        <source>ms</source>
        <translation>毫秒</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="57"/>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="39"/>
        <source>capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="40"/>
        <source>describe</source>
        <translation>描述</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="41"/>
        <source>ground</source>
        <translation>定位</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="42"/>
        <source>segment</source>
        <translation>分割</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="43"/>
        <source>lift</source>
        <translation>点云化</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="44"/>
        <source>afford</source>
        <translation>可供性</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="45"/>
        <source>plan</source>
        <translation>规划</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="46"/>
        <source>execute</source>
        <translation>执行</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="47"/>
        <source>judge</source>
        <translation>判定</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="56"/>
        <source>next</source>
        <translation>下一个</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="58"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="48"/>
        <location filename="../widgets/panels/StageListPanel.cpp" line="59"/>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <location filename="../widgets/panels/StageListPanel.cpp" line="60"/>
        <source>skipped</source>
        <translation>跳过</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::VtkView</name>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="39"/>
        <source>3D views need OpenGL 3.2, which the &quot;%1&quot; window-system platform does not provide.</source>
        <translation>三维视图需要 OpenGL 3.2，而“%1”窗口系统平台不提供。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="43"/>
        <source>No OpenGL context could be created on this display.</source>
        <translation>无法在此显示器上创建 OpenGL 上下文。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="48"/>
        <source>The OpenGL context could not be made current on this display.</source>
        <translation>无法在此显示器上激活 OpenGL 上下文。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="52"/>
        <source>OpenGL %1.%2 was found; 3D views need 3.2 or later.</source>
        <translation>检测到 OpenGL %1.%2；三维视图需要 3.2 或更高版本。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="94"/>
        <source>3D view unavailable: %1</source>
        <translation>三维视图不可用：%1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/console_main.cpp" line="29"/>
        <source>Operator console for adaptive articulated-object manipulation.
Backends come from File &gt; Settings (default: reasoner offline, grounder embedded,
variant full).</source>
        <translation>用于自适应铰接物体操作的操作员控制台。
后端来自“文件 &gt; 设置”（默认：推理器 offline，定位器 embedded，
变体 full）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="36"/>
        <source>Start an episode of this task at launch.</source>
        <translation>启动时开始此任务的回合。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="37"/>
        <source>Seed of that episode (default 0).</source>
        <translation>该回合的种子（默认 0）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="38"/>
        <source>Build this object file (or URDF sidecar) for its task instead of the embedded one.</source>
        <translation>用此物体文件（或 URDF 附带的描述文件）构建其任务，代替内置物体。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="39"/>
        <source>Run the episode to the end at launch.</source>
        <translation>启动时将回合运行到结束。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="40"/>
        <source>Once the episode is idle, save the window as a PNG.</source>
        <translation>回合空闲后，将窗口保存为 PNG。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="41"/>
        <source>Quit after that (exit status 3 if the episode could not run).</source>
        <translation>随后退出（回合无法运行时退出状态为 3）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="42"/>
        <source>User interface language, e.g. en or zh_CN (default: the system&apos;s).</source>
        <translation>用户界面语言，例如 en 或 zh_CN（默认：系统语言）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="51"/>
        <source>Episode record folder to open (adarpg episode --out DIR, or File &gt; Save).</source>
        <translation>要打开的回合记录文件夹（adarpg episode --out DIR，或“文件 &gt; 保存”）。</translation>
    </message>
</context>
</TS>
