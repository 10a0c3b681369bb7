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
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="149"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="159"/>
        <source>not started</source>
        <translation>未开始</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="205"/>
        <source>cancelling at the trainer&apos;s next report…</source>
        <translation>将在训练器下一次报告时取消…</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="226"/>
        <source>Train affordance model</source>
        <translation>训练可供性模型</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="228"/>
        <source>Views per part</source>
        <translation>每个部件的视角数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="228"/>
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
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="229"/>
        <source>Points per cloud</source>
        <translation>每个点云的点数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/AffordanceTrainingDialog.cpp" line="229"/>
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
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="58"/>
        <source>a training is already running</source>
        <translation>已有训练在运行</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="60"/>
        <source>no weights file was given</source>
        <translation>未指定权重文件</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="63"/>
        <source>epochs, batch and threads must be positive, views not negative and the learning rate above 0</source>
        <translation>轮数、批大小和线程数必须为正，视角数不能为负，学习率必须大于 0</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="104"/>
        <source>reading the part set %1</source>
        <translation>正在读取部件集 %1</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="108"/>
        <source>generating the part set (%1 views a part)</source>
        <translation>正在生成部件集（每个部件 %1 个视角）</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="121"/>
        <source>training</source>
        <translation>训练中</translation>
    </message>
    <message>
        <location filename="../widgets/session/AffordanceTrainingJob.cpp" line="152"/>
        <source>cannot move the trained weights into place at %1</source>
        <translation>无法将训练好的权重移动到 %1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AffordanceView</name>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="223"/>
        <source>threshold %1</source>
        <translation>阈值 %1</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="224"/>
        <source>affordance</source>
        <translation>可供性</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="384"/>
        <source>point %1 at %2 m (not scored yet)</source>
        <translation>点 %1，位于 %2 m（尚未评分）</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="386"/>
        <source>point %1: score %2 at %3 m, %4 the threshold</source>
        <translation>点 %1：得分 %2，位于 %3 m，%4阈值</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="389"/>
        <source>above</source>
        <translation>高于</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="389"/>
        <source>below</source>
        <translation>低于</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="401"/>
        <source>No part cloud yet: it appears after the lift stage.</source>
        <translation>尚无部件点云：它在提升阶段之后出现。</translation>
    </message>
    <message>
        <location filename="../widgets/views/AffordanceView.cpp" line="404"/>
        <source>%1 part points, %2 scene points. Drag to orbit, Shift+drag to pan, wheel to zoom, click a point to read its score.</source>
        <translation>%1 个部件点，%2 个场景点。拖动旋转，Shift+拖动平移，滚轮缩放，单击一个点查看其得分。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AnnotatePartReaction</name>
    <message>
        <location filename="../widgets/reactions/AnnotatePartReaction.cpp" line="27"/>
        <source>&amp;Annotate this part</source>
        <translation>标注此部件(&amp;A)</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/AnnotatePartReaction.cpp" line="35"/>
        <source>No part cloud yet: step the episode through the lift stage (or open a record folder) to annotate its part (%1)</source>
        <translation>尚无部件点云：将回合单步执行过提升阶段（或打开记录文件夹）后再标注其部件（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/AnnotatePartReaction.cpp" line="42"/>
        <source>Open this part cloud (%1 points, with normals) in the Annotate workspace to fit its box (%2)</source>
        <translation>在标注工作区中打开此部件点云（%1 个点，含法向）以拟合其包围盒（%2）</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/AnnotatePartReaction.cpp" line="44"/>
        <source>Open this part cloud (%1 points) in the Annotate workspace to fit its box (%2)</source>
        <translation>在标注工作区中打开此部件点云（%1 个点）以拟合其包围盒（%2）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AnnotateWorkspace</name>
    <message>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="33"/>
        <source>Open object/&amp;URDF…</source>
        <translation>打开物体/URDF(&amp;U)…</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="34"/>
        <source>Take a link of a URDF model or an object file as the part: pick it in the model&apos;s link tree and sample its surface (%1)</source>
        <translation>以 URDF 模型或物体文件的一个连杆作为部件：在模型的连杆树中选择它并采样其表面（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="73"/>
        <source>Sampling link %1 of %2…</source>
        <translation>正在采样 %2 的连杆 %1…</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="82"/>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="87"/>
        <source>annotate</source>
        <translation>标注</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotateWorkspace.cpp" line="87"/>
        <source>opened %1 (%2 points)</source>
        <translation>已打开 %1（%2 个点）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AnnotationDocument</name>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="94"/>
        <source>Fit box</source>
        <translation>拟合包围盒</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="100"/>
        <source>Surface on face %1</source>
        <translation>以面 %1 为表面</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="105"/>
        <source>Place surface plane</source>
        <translation>放置表面平面</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="112"/>
        <source>Move box</source>
        <translation>移动包围盒</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="128"/>
        <source>Brush on</source>
        <translation>画笔标为正</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationDocument.cpp" line="128"/>
        <source>Brush off</source>
        <translation>画笔标为负</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::AnnotationWorkbench</name>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="35"/>
        <source>Annotation</source>
        <translation>标注</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="44"/>
        <source>Open cloud...</source>
        <translation>打开点云...</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="45"/>
        <source>Open part...</source>
        <translation>打开部件...</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="47"/>
        <source>Fit box</source>
        <translation>拟合包围盒</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="49"/>
        <source>Box face that is the affordance surface (keys 1-6)</source>
        <translation>作为可供性表面的包围盒面（按键 1-6）</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="54"/>
        <source>Face %1</source>
        <translation>面 %1</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="61"/>
        <source>Brush: add</source>
        <translation>画笔：添加</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="62"/>
        <source>Brush: remove</source>
        <translation>画笔：移除</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="70"/>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="71"/>
        <source>Brush radius on the screen</source>
        <translation>画笔在屏幕上的半径</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="74"/>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="77"/>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="87"/>
        <source>Save part</source>
        <translation>保存部件</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="97"/>
        <source>One of the paper&apos;s eleven categories, or type a new one</source>
        <translation>论文的十一个类别之一，或输入新类别</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="99"/>
        <source>handle, cap, knob, ...</source>
        <translation>把手、瓶盖、旋钮……</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="101"/>
        <source>part set folder</source>
        <translation>部件集文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="102"/>
        <source>Choose...</source>
        <translation>选择...</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="113"/>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="122"/>
        <source>Category</source>
        <translation>类别</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="114"/>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="122"/>
        <source>Kind</source>
        <translation>种类</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="115"/>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="140"/>
        <source>Part set</source>
        <translation>部件集</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="116"/>
        <source>Labels</source>
        <translation>标签</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="119"/>
        <source>filter by category or kind</source>
        <translation>按类别或种类筛选</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="122"/>
        <source>Part</source>
        <translation>部件</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="122"/>
        <source>Positive / points</source>
        <translation>正例 / 点数</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="127"/>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="128"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="129"/>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="158"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="162"/>
        <source>Open part cloud</source>
        <translation>打开部件点云</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="163"/>
        <source>Point clouds (*.ply *.pcd);;All files (*)</source>
        <translation>点云 (*.ply *.pcd);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="167"/>
        <source>Open a part of a part set</source>
        <translation>打开部件集中的一个部件</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="168"/>
        <source>Part JSON (*.json)</source>
        <translation>部件 JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="187"/>
        <source>Part set folder</source>
        <translation>部件集文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="209"/>
        <source>Deleted %1</source>
        <translation>已删除 %1</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="247"/>
        <source>no part open</source>
        <translation>未打开部件</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="252"/>
        <source>positives %1, negatives %2</source>
        <translation>正例 %1，负例 %2</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="257"/>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="259"/>
        <source>%1 open</source>
        <translation>%1 已打开</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="282"/>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="293"/>
        <source>%1 %2 (paper %3)</source>
        <translation>%1 %2（论文 %3）</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/AnnotationWorkbench.cpp" line="301"/>
        <source>%1 %2 (new)</source>
        <translation>%1 %2（新）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::BenchmarkPanel</name>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Episodes</source>
        <translation>回合数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Successes</source>
        <translation>成功数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="36"/>
        <source>Success rate</source>
        <translation>成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="37"/>
        <source>Std over repeats</source>
        <translation>重复组间标准差</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="37"/>
        <source>Median wall (s)</source>
        <translation>墙钟时间中位数（秒）</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="37"/>
        <source>Failures</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="43"/>
        <source>Success rate per task</source>
        <translation>各任务成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="61"/>
        <source>%1: %2 episodes per task, %3 workers, %4 s wall, variant %5</source>
        <translation>%1：每个任务 %2 个回合，%3 个工作进程，墙钟 %4 秒，变体 %5</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="74"/>
        <source>The result names no configuration.</source>
        <translation>该结果未注明配置。</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="82"/>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="108"/>
        <source>success rate</source>
        <translation>成功率</translation>
    </message>
    <message>
        <location filename="../widgets/panels/BenchmarkPanel.cpp" line="122"/>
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
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="190"/>
        <source>running (%1 of %2 episodes)</source>
        <translation>运行中（%1/%2 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="192"/>
        <source>partial result, cancelled (%1 of %2 episodes)</source>
        <translation>部分结果，已取消（%1/%2 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="194"/>
        <source>finished (%1 episodes)</source>
        <translation>已完成（%1 个回合）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="202"/>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="205"/>
        <source>partial result (%1 of %2 episodes) saved to %3</source>
        <translation>部分结果（%1/%2 个回合）已保存到 %3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="209"/>
        <source>result saved to %1</source>
        <translation>结果已保存到 %1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="230"/>
        <source>Run benchmark</source>
        <translation>运行基准测试</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="231"/>
        <source>Tasks</source>
        <translation>任务</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="231"/>
        <source>Episodes per task</source>
        <translation>每个任务的回合数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="231"/>
        <source>Workers</source>
        <translation>工作进程数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="232"/>
        <source>Variant</source>
        <translation>变体</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="232"/>
        <source>Grounder</source>
        <translation>定位器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="232"/>
        <source>Timeout per episode (s)</source>
        <translation>每回合超时（秒）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="236"/>
        <source>Episode processes at a time (adarpg bench --workers)</source>
        <translation>同时运行的回合进程数（adarpg bench --workers）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="237"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="238"/>
        <source>&amp;Cancel</source>
        <translation>取消(&amp;C)</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/BenchmarkRunDialog.cpp" line="239"/>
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
        <location filename="../widgets/session/BenchmarkRunJob.cpp" line="142"/>
        <source>every episode failed the same way: %1</source>
        <translation>所有回合以同样方式失败：%1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::CameraPanel</name>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="50"/>
        <source>RGB</source>
        <translation>RGB</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="51"/>
        <source>Show the colour image (1)</source>
        <translation>显示彩色图像 (1)</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="52"/>
        <source>Depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <location filename="../widgets/panels/CameraPanel.cpp" line="53"/>
        <source>Show the depth image, colour-mapped; a grey checkerboard marks pixels without depth (2)</source>
        <translation>显示伪彩色深度图像；灰色棋盘格表示没有深度的像素 (2)</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::CameraView</name>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="39"/>
        <source>Show all proposal boxes</source>
        <translation>显示所有候选框</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="40"/>
        <source>Draw every box the grounder proposed, not only the chosen one and those that do not overlap it (IoU above %1)</source>
        <translation>绘制定位器提出的每个框，而不仅是选中的框及与之不重叠（IoU 高于 %1）的框</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="197"/>
        <source>No camera image yet.
Start a new episode and step through the capture stage.</source>
        <translation>尚无相机图像。
请开始新回合并单步通过采集阶段。</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="228"/>
        <source>No depth in this frame</source>
        <translation>此帧没有深度</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="235"/>
        <source>%1 m</source>
        <translation>%1 米</translation>
    </message>
    <message>
        <location filename="../widgets/views/CameraView.cpp" line="236"/>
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
        <location filename="../widgets/session/EpisodeMoment.cpp" line="79"/>
        <source>Call %1, line %2: %3 returned %4 in %5 ms</source>
        <translation>第 %1 次调用，第 %2 行：%3 返回 %4，用时 %5 毫秒</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="88"/>
        <source>Showing the part &quot;%1&quot; grounded at line %2%3</source>
        <translation>显示第 %2 行定位的部件“%1”%3</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="91"/>
        <source>: %1</source>
        <translation>：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeMoment.cpp" line="93"/>
        <source>Showing the episode&apos;s capture, mask and cloud</source>
        <translation>显示本回合的采集图像、掩码和点云</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeSession</name>
    <message>
        <location filename="../widgets/session/EpisodeSession.cpp" line="192"/>
        <location filename="../widgets/session/EpisodeSession.cpp" line="204"/>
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
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="66"/>
        <source>No episode</source>
        <translation>无回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="69"/>
        <source>%1, seed %2: not judged yet</source>
        <translation>%1，种子 %2：尚未判定</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="73"/>
        <source>Simulator verdict: %1, %2 %3 (needs &gt; %4)</source>
        <translation>仿真器判定：%1，%2 %3（需要 &gt; %4）</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="74"/>
        <source>SUCCESS</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/window/EpisodeStatusBar.cpp" line="74"/>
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
        <location filename="../widgets/session/EpisodeWorker.cpp" line="40"/>
        <source>re-running %1, seed %2 in a fresh scene</source>
        <translation>正在全新场景中重新运行 %1，种子 %2</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="112"/>
        <source>could not start a %1 episode (seed %2): %3</source>
        <translation>无法开始 %1 回合（种子 %2）：%3</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="131"/>
        <source>no episode is open; start a new episode first</source>
        <translation>没有打开的回合；请先开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="145"/>
        <source>unexpected failure: %1</source>
        <translation>意外故障：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="163"/>
        <source>the episode has finished; start a new one</source>
        <translation>回合已结束；请开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="179"/>
        <source>stopped by the operator</source>
        <translation>已被操作员停止</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="179"/>
        <source>paused by the operator</source>
        <translation>已被操作员暂停</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="186"/>
        <source>description replaced; the next step grounds it</source>
        <translation>描述已替换；下一步将重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="199"/>
        <source>policy code replaced; it runs at the execute stage</source>
        <translation>策略代码已替换；将在执行阶段运行</translation>
    </message>
    <message>
        <location filename="../widgets/session/EpisodeWorker.cpp" line="225"/>
        <source>box replaced by the operator&apos;s; segmenting it again</source>
        <translation>边界框已替换为操作员绘制的框；正在重新分割</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LanguageMenu</name>
    <message>
        <location filename="../widgets/window/LanguageMenu.cpp" line="89"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LinkPickerDialog</name>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="96"/>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="122"/>
        <source>Open object or URDF</source>
        <translation>打开物体或 URDF</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="97"/>
        <source>Models (*.urdf *.json);;All files (*)</source>
        <translation>模型 (*.urdf *.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="101"/>
        <source>Model folder</source>
        <translation>模型文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="123"/>
        <source>mobility.urdf, a model folder, or an adarpg.json object file</source>
        <translation>mobility.urdf、模型文件夹或 adarpg.json 物体文件</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="124"/>
        <source>File…</source>
        <translation>文件…</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="125"/>
        <source>Folder…</source>
        <translation>文件夹…</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="126"/>
        <source>Link</source>
        <translation>连杆</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="126"/>
        <source>Meshes</source>
        <translation>网格</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="127"/>
        <source>Full surface (exact normals)</source>
        <translation>完整表面（精确法向）</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="128"/>
        <source>One camera view (normals estimated)</source>
        <translation>单个相机视角（估计法向）</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="129"/>
        <source>Sampling</source>
        <translation>采样</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="130"/>
        <source>Points</source>
        <translation>点数</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="131"/>
        <source>Samples of the full surface; one view keeps what its camera sees</source>
        <translation>完整表面的采样点数；单视角保留其相机所见的点</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="132"/>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="133"/>
        <source>Seed of the samples, of the view&apos;s camera and of an object file&apos;s parameters</source>
        <translation>采样、视角相机及物体文件参数的种子</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="134"/>
        <source>Sample and open</source>
        <translation>采样并打开</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="148"/>
        <source>Choose a model first.</source>
        <translation>请先选择模型。</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="148"/>
        <source>This console cannot read models.</source>
        <translation>此控制台无法读取模型。</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="152"/>
        <source>Reading the links of %1…</source>
        <translation>正在读取 %1 的连杆…</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="187"/>
        <source>no mesh</source>
        <translation>无网格</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="192"/>
        <source>This link has no mesh to sample</source>
        <translation>此连杆没有可采样的网格</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="201"/>
        <source>%1 links, %2 with a mesh. Pick the part&apos;s link.</source>
        <translation>%1 个连杆，其中 %2 个有网格。请选择部件所在的连杆。</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="202"/>
        <source>No link of %1 has a mesh to sample.</source>
        <translation>%1 没有带可采样网格的连杆。</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="248"/>
        <source>Link &apos;%1&apos; has no mesh to sample: pick a link with a mesh (the Meshes column).</source>
        <translation>连杆 &apos;%1&apos; 没有可采样的网格：请选择有网格的连杆（见“网格”列）。</translation>
    </message>
    <message>
        <location filename="../widgets/annotate/LinkPickerDialog.cpp" line="251"/>
        <source>Link &apos;%1&apos;: %2 mesh(es).</source>
        <translation>连杆 &apos;%1&apos;：%2 个网格。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LogPanel</name>
    <message>
        <location filename="../widgets/panels/LogPanel.cpp" line="29"/>
        <source>%1  error in %2: %3</source>
        <translation>%1  %2 出错：%3</translation>
    </message>
    <message>
        <location filename="../widgets/panels/LogPanel.cpp" line="30"/>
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
        <location filename="../widgets/window/MainWindow.cpp" line="250"/>
        <source>AdaRPG Console</source>
        <translation>AdaRPG 控制台</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="257"/>
        <source>&amp;Episode</source>
        <translation>回合(&amp;E)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="263"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="258"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="275"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="150"/>
        <source>Choose a task and a seed, then start a new episode.</source>
        <translation>选择任务和种子，然后开始新回合。</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="251"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="259"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="260"/>
        <source>&amp;Train affordance model…</source>
        <translation>训练可供性模型(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="261"/>
        <source>Run &amp;benchmark…</source>
        <translation>运行基准测试(&amp;B)…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="262"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="264"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="269"/>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="270"/>
        <source>Reasoning</source>
        <translation>推理</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="271"/>
        <source>Affordance 3D</source>
        <translation>三维可供性</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="272"/>
        <source>Policy editor</source>
        <translation>策略编辑器</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="273"/>
        <source>Scene</source>
        <translation>场景</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="274"/>
        <source>Timeline</source>
        <translation>时间线</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="283"/>
        <source>train</source>
        <translation>训练</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindow.cpp" line="283"/>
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
        <location filename="../widgets/window/MainWindowSession.cpp" line="54"/>
        <source>line %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="65"/>
        <source>Line %1: %2 waits. Step (Space) runs it, Run (F5) runs the rest.</source>
        <translation>第 %1 行：%2 等待中。单步（空格）运行它，运行（F5）运行其余部分。</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="76"/>
        <source>settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="76"/>
        <source>new episodes use the new settings</source>
        <translation>新回合将使用新的设置</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="79"/>
        <source>Making the backends…</source>
        <translation>正在创建后端…</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="90"/>
        <location filename="../widgets/window/MainWindowSession.cpp" line="93"/>
        <source>record</source>
        <translation>记录</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="90"/>
        <source>opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="93"/>
        <source>saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="134"/>
        <source>Error in %1: %2</source>
        <translation>%1 出错：%2</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="151"/>
        <source>Showing the episode after the %1 stage (a new stage or a click on a skill call shows another moment)</source>
        <translation>显示 %1 阶段之后的回合（新的阶段或点击技能调用会显示另一时刻）</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="98"/>
        <source>judge</source>
        <translation>判定</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="99"/>
        <source>the simulator judges the episode a %1</source>
        <translation>仿真器判定本回合为%1</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="99"/>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowSession.cpp" line="99"/>
        <source>failure</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowWorkspaces.cpp" line="46"/>
        <source>annotate</source>
        <translation>标注</translation>
    </message>
    <message>
        <location filename="../widgets/window/MainWindowWorkspaces.cpp" line="47"/>
        <source>opened the part cloud of %1 (%2 points)</source>
        <translation>已打开 %1 的部件点云（%2 个点）</translation>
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
        <location filename="../widgets/panels/PolicyEditor.cpp" line="68"/>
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
        <location filename="../widgets/panels/PolicyPanel.cpp" line="45"/>
        <source>From a policy file</source>
        <translation>来自策略文件</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="47"/>
        <source>Edited by the operator</source>
        <translation>由操作员编辑</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="49"/>
        <source>Written by the %1 reasoner</source>
        <translation>由 %1 推理器编写</translation>
    </message>
    <message>
        <location filename="../widgets/panels/PolicyPanel.cpp" line="50"/>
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
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="102"/>
        <source>&lt;b&gt;Describe&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;Plan&lt;/b&gt; %2&lt;br&gt;&lt;b&gt;Grounder&lt;/b&gt; %3 &amp;mdash; %4&lt;br&gt;&lt;b&gt;Code from&lt;/b&gt; %5</source>
        <translation>&lt;b&gt;描述&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;规划&lt;/b&gt; %2&lt;br&gt;&lt;b&gt;定位器&lt;/b&gt; %3 &amp;mdash; %4&lt;br&gt;&lt;b&gt;代码来源&lt;/b&gt; %5</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="111"/>
        <source>Sent to the reasoner (describe):
%1</source>
        <translation>发送给推理器（描述）：
%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="114"/>
        <source>Sent to the reasoner (plan):
%1</source>
        <translation>发送给推理器（规划）：
%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="107"/>
        <source>Instruction: %1</source>
        <translation>指令：%1</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="76"/>
        <source>Instruction and prompts sent</source>
        <translation>指令与已发送的提示</translation>
    </message>
    <message>
        <location filename="../widgets/panels/ReasoningPanel.cpp" line="109"/>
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
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="64"/>
        <source>%1 was not opened: wait until the running work is done</source>
        <translation>未打开 %1：请等待正在进行的工作完成</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="91"/>
        <source>there is no episode to save</source>
        <translation>没有可保存的回合</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="121"/>
        <source>&amp;Open episode folder…</source>
        <translation>打开回合文件夹(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RecordFolderReaction.cpp" line="122"/>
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
        <source>Re-run</source>
        <translation>重新运行</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RerunReaction.cpp" line="33"/>
        <source>Run the episode again in a fresh scene from the stage selected in the timeline; earlier stages keep their recorded results</source>
        <translation>在全新场景中从时间线所选阶段重新运行本回合；之前的阶段沿用已记录的结果</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::RobotLink</name>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="30"/>
        <source>Robot: &apos;%1&apos; is not a robot URL (tcp://HOST:PORT)</source>
        <translation>机器人：&apos;%1&apos; 不是机器人 URL（tcp://HOST:PORT）</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="35"/>
        <source>Robot: connecting to %1…</source>
        <translation>机器人：正在连接 %1…</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="44"/>
        <source>Robot: not connected</source>
        <translation>机器人：未连接</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="65"/>
        <source>Robot: no link: %1</source>
        <translation>机器人：无连接：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="72"/>
        <source>Robot: %1 at %2</source>
        <translation>机器人：%1，位于 %2</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="77"/>
        <source>Robot: link lost: %1</source>
        <translation>机器人：连接丢失：%1</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="80"/>
        <source>%1, stopped (%2)</source>
        <translation>%1，已停止（%2）</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="81"/>
        <source>%1, moving</source>
        <translation>%1，运动中</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="82"/>
        <source>%1, idle</source>
        <translation>%1，空闲</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="96"/>
        <source>no robot link (Connect first): the stop reached only the episode</source>
        <translation>无机器人连接（请先连接）：停止仅作用于回合</translation>
    </message>
    <message>
        <location filename="../widgets/session/RobotLink.cpp" line="100"/>
        <source>the stop was sent but not acknowledged: %1</source>
        <translation>停止指令已发送但未确认：%1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::RobotReaction</name>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="35"/>
        <source>first motion confirmed by the operator</source>
        <translation>操作员已确认首次运动</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="44"/>
        <source>Line %1: %2 is this episode&apos;s first motion on the robot: Confirm motion (%3) lets it go, Esc stops</source>
        <translation>第 %1 行：%2 是本回合在机器人上的首次运动：确认运动（%3）放行，Esc 停止</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="64"/>
        <source>Robot: %1, not connected</source>
        <translation>机器人：%1，未连接</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="65"/>
        <source>Robot: the simulator in process</source>
        <translation>机器人：进程内的模拟器</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="72"/>
        <source>no robot URL is set (Settings: Robot); episodes run in the simulator</source>
        <translation>未设置机器人 URL（设置：机器人）；回合在模拟器中运行</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="73"/>
        <source>the robot URL &apos;%1&apos; is not tcp://HOST:PORT</source>
        <translation>机器人 URL &apos;%1&apos; 不是 tcp://HOST:PORT</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="80"/>
        <source>operator (emergency stop button or Esc)</source>
        <translation>操作员（急停按钮或 Esc）</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="93"/>
        <source>no link to %1: the stop reached the episode only (Connect links the robot)</source>
        <translation>未连接 %1：停止仅作用于回合（“连接”会连接机器人）</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="96"/>
        <source>Emergency stop: %1</source>
        <translation>急停：%1</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="97"/>
        <source>emergency stop: %1</source>
        <translation>急停：%1</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="104"/>
        <source>Connect to robot</source>
        <translation>连接机器人</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="105"/>
        <source>Link to the robot bridge server named in Settings and show its state in the status bar</source>
        <translation>连接设置中指定的机器人桥接服务器，并在状态栏显示其状态</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="106"/>
        <source>Emergency stop</source>
        <translation>急停</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="107"/>
        <source>Stop the arm now, whatever the episode is doing (Esc)</source>
        <translation>立即停止机械臂，无论回合正在做什么（Esc）</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="108"/>
        <source>Confirm motion</source>
        <translation>确认运动</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/RobotReaction.cpp" line="109"/>
        <source>Let the first motion of this episode go on the robot (%1)</source>
        <translation>放行本回合在机器人上的首次运动（%1）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SceneView</name>
    <message>
        <location filename="../widgets/views/SceneView.cpp" line="167"/>
        <source>No scene yet: start a new episode.</source>
        <translation>尚无场景：请开始新回合。</translation>
    </message>
    <message>
        <location filename="../widgets/views/SceneView.cpp" line="169"/>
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
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="59"/>
        <source>the simulator in process</source>
        <translation>进程内的模拟器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="60"/>
        <source>A robot bridge server, tcp://HOST:PORT (as adarpg episode --robot): new episodes run on it, each one&apos;s first motion waits for Confirm motion</source>
        <translation>机器人桥接服务器，tcp://HOST:PORT（同 adarpg episode --robot）：新回合在其上运行，每个回合的首次运动等待“确认运动”</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="62"/>
        <source>Robot (tcp://HOST:PORT)</source>
        <translation>机器人（tcp://HOST:PORT）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="64"/>
        <source>Model files (grounder torchscript; variants full and no-prompt)</source>
        <translation>模型文件（定位器 torchscript；变体 full 与 no-prompt）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="80"/>
        <source>Box threshold</source>
        <translation>框阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="81"/>
        <source>Text threshold</source>
        <translation>文本阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="83"/>
        <source>the embedded weights</source>
        <translation>内嵌权重</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="86"/>
        <source>Language model (reasoner openai)</source>
        <translation>语言模型（推理器 openai）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="90"/>
        <source>$OPENAI_BASE_URL, else https://api.openai.com/v1</source>
        <translation>$OPENAI_BASE_URL，否则为 https://api.openai.com/v1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="93"/>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="96"/>
        <source>Endpoint</source>
        <translation>端点</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="97"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="98"/>
        <source>Timeout per attempt</source>
        <translation>每次尝试的超时</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="99"/>
        <source>Replies</source>
        <translation>回复</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="100"/>
        <source>Reply store folder</source>
        <translation>回复存储文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="102"/>
        <source>the embedded prompts</source>
        <translation>内置提示词</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="103"/>
        <source>Prompt folder</source>
        <translation>提示词文件夹</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="107"/>
        <source>API key</source>
        <translation>API 密钥</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="109"/>
        <source>Skills</source>
        <translation>技能</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="113"/>
        <source> cm</source>
        <translation> 厘米</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="114"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="115"/>
        <source>Affordance score threshold</source>
        <translation>可供性得分阈值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="116"/>
        <source>Fraction of a step that counts as success</source>
        <translation>计为成功所需的步长比例</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="117"/>
        <source>Push, pull and move step</source>
        <translation>推、拉与移动步长</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="118"/>
        <source>Rotation step</source>
        <translation>旋转步长</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="137"/>
        <source>New episodes use these settings; the open one keeps its own.</source>
        <translation>新回合使用这些设置；已打开的回合保留其自身设置。</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="163"/>
        <source>OPENAI_API_KEY is not set in the environment (needed for remote servers only)</source>
        <translation>环境中未设置 OPENAI_API_KEY（仅远程服务器需要）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="164"/>
        <source>OPENAI_API_KEY is set in the environment; it is never stored</source>
        <translation>环境中已设置 OPENAI_API_KEY；它从不被保存</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="68"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="89"/>
        <source>SAM encoder</source>
        <translation>SAM 编码器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="71"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="90"/>
        <source>SAM decoder</source>
        <translation>SAM 解码器</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="74"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="91"/>
        <source>GroundingDINO</source>
        <translation>GroundingDINO</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="77"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="92"/>
        <source>BERT vocabulary</source>
        <translation>BERT 词表</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/SettingsDialog.cpp" line="84"/>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="93"/>
        <source>Part affordance weights</source>
        <translation>部件可供性权重</translation>
    </message>
    <message>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="103"/>
        <source>%1 file %2 does not exist</source>
        <translation>%1 文件 %2 不存在</translation>
    </message>
    <message>
        <location filename="../widgets/session/ConsoleSettings.cpp" line="105"/>
        <source>%1 file %2 is not a readable file</source>
        <translation>%1 文件 %2 不是可读文件</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SettingsReaction</name>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="49"/>
        <source>S&amp;ettings…</source>
        <translation>设置(&amp;E)…</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="77"/>
        <source>%1; the setting is kept</source>
        <translation>%1；该设置已保留</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="94"/>
        <source>%1: %2; new episodes keep the backends they had</source>
        <translation>%1：%2；新回合沿用原有后端</translation>
    </message>
    <message>
        <location filename="../widgets/reactions/SettingsReaction.cpp" line="97"/>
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
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
        <source>Line</source>
        <translation>行</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
        <source>Skill</source>
        <translation>技能</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
        <source>Arguments</source>
        <translation>参数</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../widgets/panels/SkillCallsPanel.cpp" line="20"/>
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
        <location filename="../widgets/views/VtkView.cpp" line="42"/>
        <source>No OpenGL context could be created on this display.</source>
        <translation>无法在此显示器上创建 OpenGL 上下文。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="47"/>
        <source>The OpenGL context could not be made current on this display.</source>
        <translation>无法在此显示器上激活 OpenGL 上下文。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="51"/>
        <source>OpenGL %1.%2 was found; 3D views need 3.2 or later.</source>
        <translation>检测到 OpenGL %1.%2；三维视图需要 3.2 或更高版本。</translation>
    </message>
    <message>
        <location filename="../widgets/views/VtkView.cpp" line="93"/>
        <source>3D view unavailable: %1</source>
        <translation>三维视图不可用：%1</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::WorkspaceSwitcher</name>
    <message>
        <location filename="../widgets/window/Workspaces.cpp" line="68"/>
        <source>Workspace</source>
        <translation>工作区</translation>
    </message>
    <message>
        <location filename="../widgets/window/Workspaces.cpp" line="70"/>
        <source>Episode</source>
        <translation>回合</translation>
    </message>
    <message>
        <location filename="../widgets/window/Workspaces.cpp" line="72"/>
        <source>The episode&apos;s views: camera, reasoning, affordance, policy, scene (%1)</source>
        <translation>回合的视图：相机、推理、可供性、策略、场景（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/window/Workspaces.cpp" line="73"/>
        <source>Annotate</source>
        <translation>标注</translation>
    </message>
    <message>
        <location filename="../widgets/window/Workspaces.cpp" line="74"/>
        <source>The annotation workbench: a part&apos;s box and affordance surface, into a part set (%1)</source>
        <translation>标注工作台：部件的包围盒与可供性表面，存入部件集（%1）</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/console_main.cpp" line="32"/>
        <source>Operator console for adaptive articulated-object manipulation.
Backends come from File &gt; Settings (default: reasoner offline, grounder embedded,
variant full).</source>
        <translation>用于自适应铰接物体操作的操作员控制台。
后端来自“文件 &gt; 设置”（默认：推理器 offline，定位器 embedded，
变体 full）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="39"/>
        <source>Start an episode of this task at launch.</source>
        <translation>启动时开始此任务的回合。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="40"/>
        <source>Seed of that episode (default 0).</source>
        <translation>该回合的种子（默认 0）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="42"/>
        <source>Build this object file (or URDF sidecar) for its task instead of the embedded one.</source>
        <translation>用此物体文件（或 URDF 附带的描述文件）构建其任务，代替内置物体。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="45"/>
        <source>Run the episode to the end at launch.</source>
        <translation>启动时将回合运行到结束。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="46"/>
        <source>Once the episode is idle, save the window as a PNG.</source>
        <translation>回合空闲后，将窗口保存为 PNG。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="47"/>
        <source>Quit after that (exit status 3 if the episode could not run).</source>
        <translation>随后退出（回合无法运行时退出状态为 3）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="49"/>
        <source>Open this workspace: episode (the episode&apos;s views) or annotate (the annotation workbench; an episode run or a record folder opened at launch then opens its part cloud there). Default: the one shown last.</source>
        <translation>打开此工作区：episode（回合的视图）或 annotate（标注工作台；启动时运行的回合或打开的记录文件夹随后在其中打开部件点云）。默认：上次显示的工作区。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="54"/>
        <source>User interface language, e.g. en or zh_CN (default: the system&apos;s).</source>
        <translation>用户界面语言，例如 en 或 zh_CN（默认：系统语言）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="66"/>
        <source>Episode record folder to open (adarpg episode --out DIR, or File &gt; Save).</source>
        <translation>要打开的回合记录文件夹（adarpg episode --out DIR，或“文件 &gt; 保存”）。</translation>
    </message>
</context>
</TS>
