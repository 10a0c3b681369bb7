<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>adarpg::widgets::CameraView</name>
    <message>
        <location filename="../widgets/CameraView.cpp" line="77"/>
        <source>No camera image yet.
Start a new episode and step through the capture stage.</source>
        <translation>尚无相机图像。
请开始新回合并单步通过采集阶段。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::DescriptionPanel</name>
    <message>
        <location filename="../widgets/DescriptionPanel.cpp" line="13"/>
        <source>The reasoner&apos;s description of the part to act on appears here after the describe stage. Edit it and apply to ground another part.</source>
        <translation>描述阶段之后，推理器对待操作部件的描述显示在这里。可编辑后应用，以定位另一个部件。</translation>
    </message>
    <message>
        <location filename="../widgets/DescriptionPanel.cpp" line="19"/>
        <source>Apply and re-ground</source>
        <translation>应用并重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/DescriptionPanel.cpp" line="21"/>
        <source>Use this text as the grounding prompt; the next step grounds it again</source>
        <translation>将此文本用作定位提示；下一步将重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/DescriptionPanel.cpp" line="38"/>
        <source>Nothing grounded yet for this prompt.</source>
        <translation>此提示尚未定位到任何部件。</translation>
    </message>
    <message>
        <location filename="../widgets/DescriptionPanel.cpp" line="40"/>
        <source>Grounded as &quot;%1&quot; (score %2).</source>
        <translation>定位为“%1”（得分 %2）。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeStatusBar</name>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="15"/>
        <source>variant: %1</source>
        <translation>变体：%1</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="50"/>
        <source>No episode</source>
        <translation>无回合</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="53"/>
        <source>%1, seed %2: not judged yet</source>
        <translation>%1，种子 %2：尚未判定</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="57"/>
        <source>Simulator verdict: %1, %2 %3 (needs &gt; %4)</source>
        <translation>仿真器判定：%1，%2 %3（需要 &gt; %4）</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="58"/>
        <source>SUCCESS</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeStatusBar.cpp" line="58"/>
        <source>FAILURE</source>
        <translation>失败</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeToolBar</name>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="13"/>
        <source>Episode</source>
        <translation>回合</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="17"/>
        <source>Task </source>
        <translation>任务 </translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="21"/>
        <source>The task of the next episode</source>
        <translation>下一回合的任务</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="24"/>
        <source>  Seed </source>
        <translation>  种子 </translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="28"/>
        <source>The seed of the next episode&apos;s scene and policy randomness</source>
        <translation>下一回合场景与策略随机性的种子</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="31"/>
        <source>New episode</source>
        <translation>新回合</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="34"/>
        <source>Build the scene of the chosen task and seed (%1)</source>
        <translation>按所选任务和种子构建场景（%1）</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="39"/>
        <source>Step</source>
        <translation>单步</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="42"/>
        <source>Run the next stage (Space)</source>
        <translation>运行下一阶段（空格）</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="44"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeToolBar.cpp" line="47"/>
        <source>Run the remaining stages (F5)</source>
        <translation>运行其余阶段（F5）</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::EpisodeWorker</name>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="42"/>
        <source>could not start a %1 episode (seed %2): %3</source>
        <translation>无法开始 %1 回合（种子 %2）：%3</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="49"/>
        <source>no episode is open; start a new episode first</source>
        <translation>没有打开的回合；请先开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="63"/>
        <source>unexpected failure: %1</source>
        <translation>意外故障：%1</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="79"/>
        <source>the episode has finished; start a new one</source>
        <translation>回合已结束；请开始新回合</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="97"/>
        <source>description replaced; the next step grounds it</source>
        <translation>描述已替换；下一步将重新定位</translation>
    </message>
    <message>
        <location filename="../widgets/EpisodeWorker.cpp" line="110"/>
        <source>policy code replaced; it runs at the execute stage</source>
        <translation>策略代码已替换；将在执行阶段运行</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::LogPanel</name>
    <message>
        <location filename="../widgets/LogPanel.cpp" line="26"/>
        <source>%1  error in %2: %3</source>
        <translation>%1  %2 出错：%3</translation>
    </message>
    <message>
        <location filename="../widgets/LogPanel.cpp" line="27"/>
        <source>%1  %2: %3</source>
        <translation>%1  %2：%3</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="26"/>
        <source>AdaRPG Console</source>
        <translation>AdaRPG 控制台</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="47"/>
        <source>&amp;Episode</source>
        <translation>回合(&amp;E)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="52"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="55"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="62"/>
        <source>Stages</source>
        <translation>阶段</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="63"/>
        <source>Part description</source>
        <translation>部件描述</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="64"/>
        <source>Policy code</source>
        <translation>策略代码</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="65"/>
        <source>Skill calls</source>
        <translation>技能调用</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="66"/>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="85"/>
        <source>Choose a task and a seed, then start a new episode.</source>
        <translation>选择任务和种子，然后开始新回合。</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="108"/>
        <source>episode</source>
        <translation>回合</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="108"/>
        <source>started %1, seed %2: &quot;%3&quot;</source>
        <translation>已开始 %1，种子 %2：“%3”</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="116"/>
        <source>Running %1…</source>
        <translation>正在运行 %1…</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="119"/>
        <source>Finished %1</source>
        <translation>已完成 %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="129"/>
        <source>Error in %1: %2</source>
        <translation>%1 出错：%2</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="134"/>
        <source>judge</source>
        <translation>判定</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="134"/>
        <source>the simulator judges the episode a %1</source>
        <translation>仿真器判定本回合为%1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="135"/>
        <source>success</source>
        <translation>成功</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="135"/>
        <source>failure</source>
        <translation>失败</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::PolicyEditor</name>
    <message>
        <location filename="../widgets/PolicyEditor.cpp" line="36"/>
        <source>The policy code appears here after the plan stage.</source>
        <translation>规划阶段之后，策略代码显示在这里。</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::PolicyPanel</name>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="15"/>
        <source>Apply code</source>
        <translation>应用代码</translation>
    </message>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="17"/>
        <source>Run this code at the execute stage instead of the generated plan</source>
        <translation>在执行阶段运行此代码，而非生成的规划</translation>
    </message>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="36"/>
        <source>From a policy file</source>
        <translation>来自策略文件</translation>
    </message>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="37"/>
        <source>Edited by the operator</source>
        <translation>由操作员编辑</translation>
    </message>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="40"/>
        <source>Written by the %1 reasoner</source>
        <translation>由 %1 推理器编写</translation>
    </message>
    <message>
        <location filename="../widgets/PolicyPanel.cpp" line="41"/>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::SkillCallsPanel</name>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>Line</source>
        <translation>行</translation>
    </message>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>Skill</source>
        <translation>技能</translation>
    </message>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>Arguments</source>
        <translation>参数</translation>
    </message>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location filename="../widgets/SkillCallsPanel.cpp" line="12"/>
        <source>Note</source>
        <translation>说明</translation>
    </message>
</context>
<context>
    <name>adarpg::widgets::StageListPanel</name>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="21"/>
        <source>Stage</source>
        <translation>阶段</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="21"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="21"/>
        <source>ms</source>
        <translation>毫秒</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="45"/>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="64"/>
        <source>next</source>
        <translation>下一个</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="67"/>
        <location filename="../widgets/StageListPanel.cpp" line="77"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="71"/>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <location filename="../widgets/StageListPanel.cpp" line="71"/>
        <source>skipped</source>
        <translation>跳过</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/console_main.cpp" line="47"/>
        <source>Operator console for adaptive articulated-object manipulation.
Backends: reasoner offline, grounder oracle, variant no-affordance.</source>
        <translation>自适应铰接物体操作的操作员控制台。
后端：离线推理器、真值（oracle）定位、无可供性变体。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="53"/>
        <source>Start an episode of this task at launch.</source>
        <translation>启动时开始此任务的回合。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="54"/>
        <source>Seed of that episode (default 0).</source>
        <translation>该回合的种子（默认 0）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="55"/>
        <source>Run the episode to the end at launch.</source>
        <translation>启动时将回合运行到结束。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="56"/>
        <source>Once the episode is idle, save the window as a PNG.</source>
        <translation>回合空闲后，将窗口保存为 PNG。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="57"/>
        <source>Quit after that (exit status 3 if the episode could not run).</source>
        <translation>随后退出（回合无法运行时退出状态为 3）。</translation>
    </message>
    <message>
        <location filename="../app/console_main.cpp" line="59"/>
        <source>Episode record folder to open (not supported yet; ignored).</source>
        <translation>要打开的回合记录文件夹（尚不支持；忽略）。</translation>
    </message>
</context>
</TS>
